// The event-script parser's fuzz entry point (lucid/widgets/event_script.hpp,
// docs/SCRIPT_FORMAT.md): any bytes either parse into actions that hold what
// the player relies on, or give an error naming the script and a line.
//
// Checked on success: lines increase within the text, frames never go back
// and stay within the format's limit, the clock is finite and monotone,
// every number is finite and within its documented range, commands, keys,
// buttons and gamepad buttons are known values, typed text is Unicode
// scalar values. Then the script is written back out, one action a line
// with its frame ("frame N command ..."), and parsed again: every action
// comes back the same (the format has a spelling for every value it parses,
// floats printed to 9 significant digits, strings with escapes).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include <lucid/text/utf8.hpp>
#include <lucid/ui/key_chord.hpp>
#include <lucid/widgets/event_script.hpp>

#include "tests/fuzz/fuzz_check.hpp"

namespace {

using namespace lucid;
using namespace lucid::widgets;

constexpr std::size_t max_input_bytes = 8192;
constexpr std::uint64_t max_frame = 1'000'000;  // docs/SCRIPT_FORMAT.md

std::string num(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
    return buf;
}

// Inside quotes every byte but '"', '\\' and the line's end is taken as it
// is, so any bytes (a file name need not be UTF-8) round-trip.
std::string quoted(std::string_view bytes) {
    std::string out = "\"";
    for (char c : bytes) {
        if (c == '"' || c == '\\') out += '\\', out += c;
        else if (c == '\n') out += "\\n";
        else out += c;
    }
    return out + "\"";
}

std::string mods_text(ui::Modifiers m) {
    std::string out;
    const std::pair<ui::Modifiers, const char*> names[] = {
        {ui::mod_control, "ctrl"}, {ui::mod_shift, "shift"}, {ui::mod_alt, "alt"}, {ui::mod_super, "super"}};
    for (const auto& [bit, name] : names)
        if (m & bit) out += (out.empty() ? "" : "+") + std::string(name);
    return out;
}

std::string point_text(const ScriptPoint& p) {
    if (p.target.empty()) return num(p.x) + " " + num(p.y);
    return "@" + p.target + ":" + num(p.x) + "," + num(p.y);
}

const char* command_name(ScriptCommand c) {
    static constexpr const char* names[] = {"move",    "press",  "release", "click",  "drag",
                                            "scroll",  "key",    "keydown", "keyup",  "type",
                                            "resize",  "scale",  "focus",   "gamepad", "screenshot"};
    return names[static_cast<int>(c)];
}

std::string write_action(const ScriptAction& a) {
    std::string s = "frame " + std::to_string(a.frame) + " " + command_name(a.command) + " ";
    static constexpr const char* buttons[] = {"left", "right", "middle"};
    static constexpr const char* pads[] = {"up", "down", "left", "right", "accept", "back", "prev", "next", "start"};
    switch (a.command) {
        case ScriptCommand::move: s += point_text(a.at); break;
        case ScriptCommand::press:
        case ScriptCommand::release:
        case ScriptCommand::click:
            s += point_text(a.at) + " " + buttons[static_cast<int>(a.button)];
            if (a.mods) s += " " + mods_text(a.mods);
            break;
        case ScriptCommand::drag: s += point_text(a.at) + " " + point_text(a.to) + " " + std::to_string(a.steps); break;
        case ScriptCommand::scroll: s += point_text(a.at) + " " + num(a.dy) + " " + num(a.dx); break;
        case ScriptCommand::key:
        case ScriptCommand::key_down:
        case ScriptCommand::key_up: {
            const std::string m = mods_text(a.mods);
            s += m + (m.empty() ? "" : "+") + std::string(ui::key_name(a.key));
            break;
        }
        case ScriptCommand::type: {
            std::string utf8;
            for (char32_t c : a.text) append_utf8(utf8, c);
            s += quoted(utf8);
            break;
        }
        case ScriptCommand::resize: s += num(a.width) + " " + num(a.height); break;
        case ScriptCommand::scale: s += num(a.scale); break;
        case ScriptCommand::focus: s += a.focused ? "in" : "out"; break;
        case ScriptCommand::gamepad: s += pads[static_cast<int>(a.pad)]; break;
        case ScriptCommand::screenshot: s += quoted(a.path); break;
    }
    return s + "\n";
}

bool same_point(const ScriptPoint& a, const ScriptPoint& b) { return a.target == b.target && a.x == b.x && a.y == b.y; }

bool same_action(const ScriptAction& a, const ScriptAction& b) {
    return a.command == b.command && a.frame == b.frame && same_point(a.at, b.at) && same_point(a.to, b.to) &&
           a.button == b.button && a.steps == b.steps && a.dx == b.dx && a.dy == b.dy && a.key == b.key &&
           a.mods == b.mods && a.text == b.text && a.width == b.width && a.height == b.height && a.scale == b.scale &&
           a.focused == b.focused && a.pad == b.pad && a.path == b.path;
}

bool finite_point(const ScriptPoint& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && p.target.find_first_of(" \t\r\n\":") == std::string::npos;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > max_input_bytes) return 0;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    int lines = 1;
    for (char c : text) lines += c == '\n';

    auto script = parse_event_script(text, "fuzz");
    if (!script) {
        // "fuzz:N: what", N a line of the text.
        const std::string& m = script.error().message;
        LUCID_REQUIRE(script.error().code == ErrorCode::invalid_argument);
        LUCID_REQUIRE(m.starts_with("fuzz:"));
        const std::size_t colon = m.find(':', 5);
        LUCID_REQUIRE(colon != std::string::npos && colon > 5 && m.size() > colon + 2);
        const int line = std::stoi(m.substr(5, colon - 5));
        LUCID_REQUIRE(line >= 1 && line <= lines);
        return 0;
    }

    int previous_line = 0;
    std::uint64_t previous_frame = 0;
    double previous_seconds = 0;
    std::string written;
    for (const ScriptAction& a : script->actions) {
        LUCID_REQUIRE(static_cast<int>(a.command) <= static_cast<int>(ScriptCommand::screenshot));
        LUCID_REQUIRE(a.line > previous_line && a.line <= lines);
        LUCID_REQUIRE(a.frame >= previous_frame && a.frame <= max_frame);
        LUCID_REQUIRE(std::isfinite(a.seconds) && a.seconds >= previous_seconds);
        previous_line = a.line, previous_frame = a.frame, previous_seconds = a.seconds;
        LUCID_REQUIRE(finite_point(a.at) && finite_point(a.to));
        LUCID_REQUIRE(static_cast<int>(a.button) <= 2);
        LUCID_REQUIRE(a.steps >= 1 && a.steps <= 1000);
        LUCID_REQUIRE(std::isfinite(a.dx) && std::isfinite(a.dy));
        LUCID_REQUIRE(a.mods <= 15);
        if (a.command == ScriptCommand::key || a.command == ScriptCommand::key_down || a.command == ScriptCommand::key_up)
            LUCID_REQUIRE(a.key != ui::Key::unknown && ui::key_name(a.key) != "unknown");
        for (char32_t c : a.text) LUCID_REQUIRE(c <= 0x10FFFF && !(c >= 0xD800 && c <= 0xDFFF));
        if (a.command == ScriptCommand::resize)
            LUCID_REQUIRE(a.width > 0 && a.height > 0 && a.width <= 16384 && a.height <= 16384);
        LUCID_REQUIRE(a.scale > 0 && a.scale <= 8);
        LUCID_REQUIRE(static_cast<int>(a.pad) <= static_cast<int>(ui::GamepadButton::start));
        if (a.command == ScriptCommand::screenshot) LUCID_REQUIRE(!a.path.empty());
        written += write_action(a);
    }
    LUCID_REQUIRE(script->last_frame() == previous_frame);

    auto again = parse_event_script(written, "written");
    if (!again) std::fprintf(stderr, "%s\n---\n%s", again.error().message.c_str(), written.c_str());
    LUCID_REQUIRE(again.ok());
    LUCID_REQUIRE(again->actions.size() == script->actions.size());
    for (std::size_t i = 0; i < script->actions.size(); ++i) {
        LUCID_REQUIRE(again->actions[i].line == static_cast<int>(i) + 1);
        LUCID_REQUIRE(same_action(again->actions[i], script->actions[i]));
    }
    return 0;
}
