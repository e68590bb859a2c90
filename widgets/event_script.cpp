#include <lucid/widgets/event_script.hpp>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <lucid/text/utf8.hpp>
#include <lucid/ui/key_chord.hpp>

namespace lucid::widgets {

namespace {

// Far beyond any script a person writes; keeps a typo like "frame 1e9"
// from turning into a run that never ends.
constexpr std::uint64_t max_frame = 1'000'000;
constexpr int max_drag_steps = 1000;
constexpr float max_viewport_side = 16384;
constexpr float max_content_scale = 8;

struct NamedPad {
    std::string_view name;
    ui::GamepadButton button;
};
constexpr NamedPad pad_names[] = {
    {"up", ui::GamepadButton::dpad_up},       {"down", ui::GamepadButton::dpad_down},
    {"left", ui::GamepadButton::dpad_left},   {"right", ui::GamepadButton::dpad_right},
    {"accept", ui::GamepadButton::accept},    {"back", ui::GamepadButton::back},
    {"prev", ui::GamepadButton::tab_prev},    {"next", ui::GamepadButton::tab_next},
    {"start", ui::GamepadButton::start},
};

struct NamedCommand {
    std::string_view name;
    ScriptCommand command;
};
constexpr NamedCommand command_names[] = {
    {"move", ScriptCommand::move},       {"press", ScriptCommand::press},       {"release", ScriptCommand::release},
    {"click", ScriptCommand::click},     {"drag", ScriptCommand::drag},         {"scroll", ScriptCommand::scroll},
    {"key", ScriptCommand::key},         {"keydown", ScriptCommand::key_down},  {"keyup", ScriptCommand::key_up},
    {"type", ScriptCommand::type},       {"resize", ScriptCommand::resize},     {"scale", ScriptCommand::scale},
    {"focus", ScriptCommand::focus},     {"gamepad", ScriptCommand::gamepad},   {"screenshot", ScriptCommand::screenshot},
};

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) {
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    }
    return out;
}

struct Token {
    std::string text;
    bool quoted = false;
};

// What one line is being parsed against: its tokens, the reading position
// and the way to word an error.
class LineParser {
public:
    LineParser(std::string_view source, int line) : source_(source), line_(line) {}

    Status read(std::string_view line);  // splits the line into tokens

    Error error(const std::string& message) const {
        return make_error(ErrorCode::invalid_argument, std::string(source_) + ":" + std::to_string(line_) + ": " + message);
    }
    bool at_end() const { return pos_ >= tokens_.size(); }
    const Token* peek() const { return at_end() ? nullptr : &tokens_[pos_]; }
    const Token& take() { return tokens_[pos_++]; }

    Result<std::string> word(const char* what) {
        if (at_end()) return error(std::string("missing ") + what);
        return take().text;
    }

    Result<float> number(const char* what) {
        if (at_end()) return error(std::string("missing ") + what);
        const Token& t = take();
        auto v = parse_float(t.text);
        if (!v) return error(std::string(what) + " '" + t.text + "' is not a finite number");
        return *v;
    }

    Result<std::uint64_t> whole(const char* what, std::uint64_t most) {
        if (at_end()) return error(std::string("missing ") + what);
        const Token& t = take();
        std::uint64_t v = 0;
        const char* end = t.text.data() + t.text.size();
        const auto r = std::from_chars(t.text.data(), end, v);
        if (t.quoted || r.ec != std::errc{} || r.ptr != end) {
            return error(std::string(what) + " '" + t.text + "' is not a whole number");
        }
        if (v > most) return error(std::string(what) + " " + t.text + " is above the limit of " + std::to_string(most));
        return v;
    }

    // "X Y" or "@name" or "@name:FX,FY".
    Result<ScriptPoint> point(const char* what) {
        if (at_end()) return error(std::string("missing ") + what + " (X Y, or @name)");
        if (!peek()->quoted && !peek()->text.empty() && peek()->text[0] == '@') return target(take().text, what);
        auto x = number("x");
        if (!x) return x.error();
        auto y = number("y");
        if (!y) return y.error();
        return ScriptPoint{{}, *x, *y};
    }

    // Anything left over is a mistake worth naming.
    Status finish(std::string_view command) const {
        if (at_end()) return Ok{};
        return error("unexpected '" + tokens_[pos_].text + "' after " + std::string(command));
    }

    static std::optional<float> parse_float(std::string_view s) {
        float v = 0;
        const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
        if (r.ec != std::errc{} || r.ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
        return v;
    }

private:
    Result<ScriptPoint> target(const std::string& text, const char* what) {
        const std::string_view spec = std::string_view(text).substr(1);
        const std::size_t colon = spec.find(':');
        ScriptPoint p{std::string(spec.substr(0, colon)), 0.5f, 0.5f};
        if (p.target.empty()) return error(std::string(what) + " '" + text + "' has no target name after '@'");
        if (colon == std::string_view::npos) return p;
        const std::string_view fractions = spec.substr(colon + 1);
        const std::size_t comma = fractions.find(',');
        const auto fx = comma == std::string_view::npos ? std::nullopt : parse_float(fractions.substr(0, comma));
        const auto fy = comma == std::string_view::npos ? std::nullopt : parse_float(fractions.substr(comma + 1));
        if (!fx || !fy) {
            return error(std::string(what) + " '" + text + "': after ':' comes FX,FY, fractions of the target's box");
        }
        p.x = *fx;
        p.y = *fy;
        return p;
    }

    std::string_view source_;
    int line_;
    std::vector<Token> tokens_;
    std::size_t pos_ = 0;
};

// Words and "quoted strings" (escapes \" \\ \n \t \u{HEX}); '#' outside
// quotes starts a comment.
Status LineParser::read(std::string_view line) {
    std::vector<Token>& tokens = tokens_;
    std::size_t i = 0;
    while (i < line.size()) {
        const char c = line[i];
        if (c == ' ' || c == '\t' || c == '\r') {
            ++i;
        } else if (c == '#') {
            break;
        } else if (c == '"') {
            Token t{{}, true};
            ++i;
            bool closed = false;
            while (i < line.size()) {
                const char d = line[i++];
                if (d == '"') {
                    closed = true;
                    break;
                }
                if (d != '\\') {
                    t.text += d;
                    continue;
                }
                if (i >= line.size()) break;
                const char e = line[i++];
                if (e == '"' || e == '\\') t.text += e;
                else if (e == 'n') t.text += '\n';
                else if (e == 't') t.text += '\t';
                else if (e == 'u' && i < line.size() && line[i] == '{') {
                    const std::size_t close = line.find('}', i);
                    std::uint32_t cp = 0;
                    const char* b = line.data() + i + 1;
                    const char* end = close == std::string_view::npos ? nullptr : line.data() + close;
                    if (!end || std::from_chars(b, end, cp, 16).ptr != end || end == b || cp > 0x10FFFF ||
                        (cp >= 0xD800 && cp <= 0xDFFF)) {
                        return error("'\\u{...}' needs a Unicode scalar value in hexadecimal");
                    }
                    append_utf8(t.text, static_cast<char32_t>(cp));
                    i = close + 1;
                } else {
                    return error(std::string("unknown escape '\\") + e + "' in a string (use \\\" \\\\ \\n \\t \\u{HEX})");
                }
            }
            if (!closed) return error("the string is not closed (a '\"' is missing)");
            tokens.push_back(std::move(t));
        } else {
            const std::size_t start = i;
            while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r' && line[i] != '"') ++i;
            tokens.push_back({std::string(line.substr(start, i - start)), false});
        }
    }
    return Ok{};
}

std::string command_list() {
    std::string s;
    for (const auto& c : command_names) s += (s.empty() ? "" : ", ") + std::string(c.name);
    return s + ", wait, fps";
}

std::optional<ui::PointerButton> button_from_name(std::string_view name) {
    if (name == "left") return ui::PointerButton::left;
    if (name == "right") return ui::PointerButton::right;
    if (name == "middle") return ui::PointerButton::middle;
    return std::nullopt;
}

// Pointer commands end with an optional button and modifiers, in any order.
Status pointer_options(LineParser& p, ScriptAction& a, std::string_view command) {
    while (!p.at_end()) {
        const std::string w = lower(p.take().text);
        if (auto b = button_from_name(w)) a.button = *b;
        else if (auto m = ui::parse_modifiers(w)) a.mods |= *m;
        else {
            return p.error("'" + w + "' after " + std::string(command) +
                           " is neither a button (left, right, middle) nor modifiers (ctrl, shift, alt, super, joined by '+')");
        }
    }
    return Ok{};
}

Status parse_command(LineParser& p, ScriptCommand command, std::string_view name, ScriptAction& a) {
    a.command = command;
    switch (command) {
        case ScriptCommand::move:
        case ScriptCommand::press:
        case ScriptCommand::release:
        case ScriptCommand::click: {
            auto at = p.point("point");
            if (!at) return at.error();
            a.at = std::move(*at);
            if (command == ScriptCommand::move) return p.finish(name);
            return pointer_options(p, a, name);
        }
        case ScriptCommand::drag: {
            auto from = p.point("start point");
            if (!from) return from.error();
            auto to = p.point("end point");
            if (!to) return to.error();
            a.at = std::move(*from);
            a.to = std::move(*to);
            if (!p.at_end()) {
                auto steps = p.whole("drag steps", max_drag_steps);
                if (!steps) return steps.error();
                if (*steps == 0) return p.error("a drag needs at least 1 step");
                a.steps = static_cast<int>(*steps);
            }
            return p.finish(name);
        }
        case ScriptCommand::scroll: {
            auto at = p.point("point");
            if (!at) return at.error();
            a.at = std::move(*at);
            auto dy = p.number("scroll lines (dy)");
            if (!dy) return dy.error();
            a.dy = *dy;
            if (!p.at_end()) {
                auto dx = p.number("horizontal scroll lines (dx)");
                if (!dx) return dx.error();
                a.dx = *dx;
            }
            return p.finish(name);
        }
        case ScriptCommand::key:
        case ScriptCommand::key_down:
        case ScriptCommand::key_up: {
            auto chord_text = p.word("key (like tab, enter, ctrl+c)");
            if (!chord_text) return chord_text.error();
            const auto chord = parse_key_chord(*chord_text);
            if (!chord) {
                return p.error("unknown key '" + *chord_text + "' (modifiers ctrl, shift, alt, super joined by '+' to one of: " +
                               ui::key_name_list() + ")");
            }
            a.key = chord->key;
            a.mods = chord->mods;
            return p.finish(name);
        }
        case ScriptCommand::type: {
            auto text = p.word("text to type (a \"quoted string\")");
            if (!text) return text.error();
            if (find_invalid_utf8(*text)) return p.error("the text to type is not valid UTF-8");
            a.text = decode_utf8(*text);
            return p.finish(name);
        }
        case ScriptCommand::resize: {
            auto w = p.number("width");
            if (!w) return w.error();
            auto h = p.number("height");
            if (!h) return h.error();
            if (*w <= 0 || *h <= 0 || *w > max_viewport_side || *h > max_viewport_side) {
                return p.error("resize needs a width and height above 0 and at most " +
                               std::to_string(static_cast<int>(max_viewport_side)));
            }
            a.width = *w;
            a.height = *h;
            return p.finish(name);
        }
        case ScriptCommand::scale: {
            auto s = p.number("content scale");
            if (!s) return s.error();
            if (*s <= 0 || *s > max_content_scale) return p.error("the content scale must be above 0 and at most 8");
            a.scale = *s;
            return p.finish(name);
        }
        case ScriptCommand::focus: {
            auto w = p.word("in or out");
            if (!w) return w.error();
            const std::string v = lower(*w);
            if (v != "in" && v != "out") return p.error("focus takes 'in' or 'out', not '" + *w + "'");
            a.focused = v == "in";
            return p.finish(name);
        }
        case ScriptCommand::gamepad: {
            auto w = p.word("gamepad button");
            if (!w) return w.error();
            const std::string v = lower(*w);
            for (const NamedPad& n : pad_names) {
                if (n.name == v) {
                    a.pad = n.button;
                    return p.finish(name);
                }
            }
            return p.error("unknown gamepad button '" + *w + "' (up, down, left, right, accept, back, prev, next, start)");
        }
        case ScriptCommand::screenshot: {
            auto path = p.word("file name");
            if (!path) return path.error();
            if (path->empty()) return p.error("the screenshot file name is empty");
            a.path = std::move(*path);
            return p.finish(name);
        }
    }
    return p.error("unhandled command");
}

}  // namespace

Result<EventScript> parse_event_script(std::string_view text, std::string_view source) {
    EventScript script;
    std::uint64_t cursor = 0;   // the previous action's frame
    int cursor_line = 0;        // where it was set, for messages
    double fps = 60;
    double seconds = 0;               // the clock at frame `clock_frame`
    std::uint64_t clock_frame = 0;
    int line_number = 0;
    for (std::size_t start = 0; start <= text.size();) {
        const std::size_t end = std::min(text.find('\n', start), text.size());
        const std::string_view line = text.substr(start, end - start);
        start = end + 1;
        ++line_number;
        LineParser p(source, line_number);
        if (auto ok = p.read(line); !ok) return ok.error();
        if (p.at_end()) continue;
        if (p.peek()->quoted) return p.error("a line starts with a command, not a string");
        std::string head = lower(p.take().text);

        if (head == "fps") {
            auto v = p.number("frames per second");
            if (!v) return v.error();
            if (*v < 1 || *v > 1000) return p.error("fps must be between 1 and 1000");
            fps = *v;
            if (auto ok = p.finish("fps"); !ok) return ok.error();
            continue;
        }
        if (head == "wait") {
            auto n = p.whole("frame count", max_frame);
            if (!n) return n.error();
            if (auto ok = p.finish("wait"); !ok) return ok.error();
            cursor += *n;
            if (cursor > max_frame) return p.error("the script goes past frame " + std::to_string(max_frame));
            continue;
        }

        std::uint64_t frame = cursor + 1;
        if (head == "frame" || head == "at") {
            if (head == "frame") {
                auto n = p.whole("frame number", max_frame);
                if (!n) return n.error();
                frame = *n;
            } else {
                auto at_seconds = p.number("time in seconds");
                if (!at_seconds) return at_seconds.error();
                if (*at_seconds < 0) return p.error("the time must not be negative");
                // Checked before rounding: llround of a time like 1e30 s is out
                // of range, and its result (LLONG_MIN) made the frame UB.
                const double f = static_cast<double>(*at_seconds) * fps;
                if (f >= static_cast<double>(max_frame) + 0.5) {
                    return p.error("the time is past frame " + std::to_string(max_frame));
                }
                frame = static_cast<std::uint64_t>(std::llround(f));
            }
            if (frame < cursor) {
                return p.error("frame " + std::to_string(frame) + " comes before frame " + std::to_string(cursor) +
                               " of line " + std::to_string(cursor_line) + " (frames never go back)");
            }
            auto cmd = p.word("command after the frame");
            if (!cmd) return cmd.error();
            head = lower(*cmd);
        }
        if (frame > max_frame) return p.error("the script goes past frame " + std::to_string(max_frame));

        const NamedCommand* command = nullptr;
        for (const NamedCommand& c : command_names) {
            if (c.name == head) command = &c;
        }
        if (!command) return p.error("unknown command '" + head + "' (commands: " + command_list() + ")");
        ScriptAction a;
        a.line = line_number;
        a.frame = frame;
        seconds += static_cast<double>(frame - clock_frame) / fps;
        clock_frame = frame;
        a.seconds = seconds;
        if (auto ok = parse_command(p, command->command, command->name, a); !ok) return ok.error();
        script.actions.push_back(std::move(a));
        cursor = frame;
        cursor_line = line_number;
    }
    return script;
}

Result<EventScript> load_event_script(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
        return make_error(ErrorCode::file_not_found, "script file '" + path + "' does not exist");
    }
    if (std::filesystem::is_directory(path, ec)) {
        return make_error(ErrorCode::file_unreadable, "script path '" + path + "' is a directory");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) return make_error(ErrorCode::file_unreadable, "script file '" + path + "' cannot be opened");
    std::stringstream text;
    text << in.rdbuf();
    if (in.bad()) return make_error(ErrorCode::file_unreadable, "script file '" + path + "' could not be read");
    return parse_event_script(text.str(), std::filesystem::path(path).filename().string());
}

// ---- The player ---------------------------------------------------------------

ScriptPlayer::ScriptPlayer(const EventScript& script, TargetLookup targets)
    : script_(script), targets_(std::move(targets)) {}

Result<std::pair<float, float>> ScriptPlayer::resolve(const ScriptAction& a, const ScriptPoint& p) const {
    if (p.target.empty()) return std::pair{p.x, p.y};
    const auto box = targets_ ? targets_(p.target) : std::nullopt;
    if (!box) {
        return make_error(ErrorCode::invalid_argument, "line " + std::to_string(a.line) + ": no target named '" +
                                                           p.target + "' is on screen at frame " + std::to_string(a.frame));
    }
    return std::pair{box->x + box->width * p.x, box->y + box->height * p.y};
}

Status ScriptPlayer::send(const ScriptAction& a, const EventSink& sink, std::vector<std::string>& screenshots) {
    auto button = [&](float x, float y, bool pressed) {
        const std::uint8_t clicks = pressed ? clicks_.press(a.button, x, y, a.seconds) : clicks_.last();
        sink(ui::PointerButtonEvent{x, y, a.button, pressed, a.mods, clicks});
    };
    switch (a.command) {
        case ScriptCommand::move:
        case ScriptCommand::press:
        case ScriptCommand::release:
        case ScriptCommand::click:
        case ScriptCommand::scroll: {
            auto at = resolve(a, a.at);
            if (!at) return at.error();
            const auto [x, y] = *at;
            sink(ui::PointerMove{x, y});  // a person moves there first: hover is right
            if (a.command == ScriptCommand::press || a.command == ScriptCommand::click) button(x, y, true);
            if (a.command == ScriptCommand::release || a.command == ScriptCommand::click) button(x, y, false);
            if (a.command == ScriptCommand::scroll) sink(ui::Scroll{x, y, a.dx, a.dy});
            return Ok{};
        }
        case ScriptCommand::drag: {
            // Both ends are resolved before anything moves (a dragged target
            // moves with the pointer).
            auto from = resolve(a, a.at);
            if (!from) return from.error();
            auto to = resolve(a, a.to);
            if (!to) return to.error();
            const auto [x0, y0] = *from;
            const auto [x1, y1] = *to;
            sink(ui::PointerMove{x0, y0});
            button(x0, y0, true);
            for (int i = 1; i <= a.steps; ++i) {
                const float t = static_cast<float>(i) / static_cast<float>(a.steps);
                sink(ui::PointerMove{x0 + (x1 - x0) * t, y0 + (y1 - y0) * t});
            }
            button(x1, y1, false);
            return Ok{};
        }
        case ScriptCommand::key:
            sink(ui::KeyEvent{a.key, true, false, a.mods});
            sink(ui::KeyEvent{a.key, false, false, a.mods});
            return Ok{};
        case ScriptCommand::key_down: sink(ui::KeyEvent{a.key, true, false, a.mods}); return Ok{};
        case ScriptCommand::key_up: sink(ui::KeyEvent{a.key, false, false, a.mods}); return Ok{};
        case ScriptCommand::type:
            for (char32_t c : a.text) sink(ui::TextInput{c});
            return Ok{};
        case ScriptCommand::resize: sink(ui::Resize{a.width, a.height}); return Ok{};
        case ScriptCommand::scale: sink(ui::ContentScale{a.scale}); return Ok{};
        case ScriptCommand::focus:
            if (!a.focused) clicks_.reset();
            sink(ui::WindowFocus{a.focused});
            return Ok{};
        case ScriptCommand::gamepad:
            sink(ui::GamepadEvent{a.pad, true});
            sink(ui::GamepadEvent{a.pad, false});
            return Ok{};
        case ScriptCommand::screenshot: screenshots.push_back(a.path); return Ok{};
    }
    return Ok{};
}

Status ScriptPlayer::play(std::uint64_t frame, const EventSink& sink, std::vector<std::string>& screenshots) {
    while (next_ < script_.actions.size() && script_.actions[next_].frame <= frame) {
        const ScriptAction& a = script_.actions[next_++];
        if (auto ok = send(a, sink, screenshots); !ok) return ok;
    }
    return Ok{};
}

}  // namespace lucid::widgets
