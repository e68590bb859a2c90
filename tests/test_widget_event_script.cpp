// Scripted input: the text format (every command, frames, errors with line
// numbers) and the player (the exact events it sends, and a script driving
// a real widget through a Context).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include <unistd.h>

#include "support/widget_harness.hpp"
#include <lucid/widgets/checkbox.hpp>
#include <lucid/widgets/event_script.hpp>

using namespace lucid;
using namespace lucid::widgets;

namespace {

EventScript parse_ok(std::string_view text) {
    auto s = parse_event_script(text, "t.script");
    EXPECT_TRUE(s) << s.error().message;
    return s ? std::move(s).value() : EventScript{};
}

// The message of a refused script; it must name the script and the line.
std::string refused(std::string_view text, int line) {
    auto s = parse_event_script(text, "t.script");
    EXPECT_FALSE(s) << "accepted: " << text;
    if (s) return {};
    EXPECT_EQ(s.error().code, ErrorCode::invalid_argument);
    const std::string prefix = "t.script:" + std::to_string(line) + ": ";
    EXPECT_EQ(s.error().message.rfind(prefix, 0), 0u) << s.error().message;
    return s.error().message;
}

// Records what a player sends, one readable line per event.
struct Recorder {
    std::vector<std::string> lines;
    EventSink sink() {
        return [this](const ui::Event& e) { lines.push_back(describe(e)); };
    }
    static std::string describe(const ui::Event& e) {
        char buf[96];
        if (auto* m = std::get_if<ui::PointerMove>(&e)) std::snprintf(buf, sizeof buf, "move %g %g", m->x, m->y);
        else if (auto* b = std::get_if<ui::PointerButtonEvent>(&e))
            std::snprintf(buf, sizeof buf, "%s %g %g b%d m%d", b->pressed ? "down" : "up", b->x, b->y, int(b->button), b->mods);
        else if (auto* s = std::get_if<ui::Scroll>(&e)) std::snprintf(buf, sizeof buf, "scroll %g %g %g %g", s->x, s->y, s->dx, s->dy);
        else if (auto* k = std::get_if<ui::KeyEvent>(&e))
            std::snprintf(buf, sizeof buf, "key %s %s m%d", std::string(key_name(k->key)).c_str(), k->pressed ? "down" : "up", k->mods);
        else if (auto* t = std::get_if<ui::TextInput>(&e)) std::snprintf(buf, sizeof buf, "text U+%04X", unsigned(t->code_point));
        else if (auto* r = std::get_if<ui::Resize>(&e)) std::snprintf(buf, sizeof buf, "resize %g %g", r->width, r->height);
        else if (auto* c = std::get_if<ui::ContentScale>(&e)) std::snprintf(buf, sizeof buf, "scale %g", c->scale);
        else if (auto* f = std::get_if<ui::WindowFocus>(&e)) std::snprintf(buf, sizeof buf, "focus %d", f->focused);
        else if (auto* g = std::get_if<ui::GamepadEvent>(&e)) std::snprintf(buf, sizeof buf, "pad %d %d", int(g->button), g->pressed);
        else std::snprintf(buf, sizeof buf, "?");
        return buf;
    }
};

}  // namespace

TEST(EventScriptParse, EveryCommandWithItsArguments) {
    const EventScript s = parse_ok(R"(# a comment line
move 120 40
press 10.5 20 right
release 10.5 20 right shift
click @ok ctrl+shift
drag @slider:0,0.5 @slider:1,0.5 8
scroll 300 200 -3
scroll @log 2 0.5
key ctrl+z
keydown shift+tab
keyup escape
type "h\u{e9}llo \"w\"\n"
resize 1024 700.5
scale 1.5
focus out
gamepad next
screenshot "out dir/shot.png"  # trailing comment
)");
    ASSERT_EQ(s.actions.size(), 16u);
    const auto& a = s.actions;
    EXPECT_EQ(a[0].command, ScriptCommand::move);
    EXPECT_EQ(a[0].line, 2);
    EXPECT_EQ(a[0].at.x, 120);
    EXPECT_EQ(a[0].at.y, 40);
    EXPECT_TRUE(a[0].at.target.empty());
    EXPECT_EQ(a[1].command, ScriptCommand::press);
    EXPECT_EQ(a[1].at.x, 10.5f);
    EXPECT_EQ(a[1].button, ui::PointerButton::right);
    EXPECT_EQ(a[2].mods, ui::mod_shift);
    EXPECT_EQ(a[3].command, ScriptCommand::click);
    EXPECT_EQ(a[3].at.target, "ok");
    EXPECT_EQ(a[3].at.x, 0.5f);  // the centre
    EXPECT_EQ(a[3].at.y, 0.5f);
    EXPECT_EQ(a[3].mods, ui::mod_control | ui::mod_shift);
    EXPECT_EQ(a[4].command, ScriptCommand::drag);
    EXPECT_EQ(a[4].at.target, "slider");
    EXPECT_EQ(a[4].at.x, 0.0f);
    EXPECT_EQ(a[4].to.x, 1.0f);
    EXPECT_EQ(a[4].steps, 8);
    EXPECT_EQ(a[5].dy, -3);
    EXPECT_EQ(a[5].dx, 0);
    EXPECT_EQ(a[6].at.target, "log");
    EXPECT_EQ(a[6].dy, 2);
    EXPECT_EQ(a[6].dx, 0.5f);
    EXPECT_EQ(a[7].key, ui::Key::z);
    EXPECT_EQ(a[7].mods, ui::mod_control);
    EXPECT_EQ(a[8].command, ScriptCommand::key_down);
    EXPECT_EQ(a[8].key, ui::Key::tab);
    EXPECT_EQ(a[8].mods, ui::mod_shift);
    EXPECT_EQ(a[9].command, ScriptCommand::key_up);
    EXPECT_EQ(a[9].key, ui::Key::escape);
    EXPECT_EQ(a[10].text, U"h\u00e9llo \"w\"\n");
    EXPECT_EQ(a[11].width, 1024);
    EXPECT_EQ(a[11].height, 700.5f);
    EXPECT_EQ(a[12].scale, 1.5f);
    EXPECT_FALSE(a[13].focused);
    EXPECT_EQ(a[14].pad, ui::GamepadButton::tab_next);
    EXPECT_EQ(a[15].command, ScriptCommand::screenshot);
    EXPECT_EQ(a[15].path, "out dir/shot.png");
    EXPECT_EQ(a[15].line, 17);
}

TEST(EventScriptParse, FramesFollowLinesFrameAtAndWait) {
    const EventScript s = parse_ok(
        "move 1 1\n"           // frame 1: the first frame after the first drawing
        "move 2 2\n"           // 2
        "frame 10 move 3 3\n"  // 10
        "frame 10 move 4 4\n"  // 10 again: the same frame
        "move 5 5\n"           // 11
        "wait 5\n"
        "move 6 6\n"           // 17
        "fps 30\n"
        "at 1.5 move 7 7\n"    // 45
        "AT 2 KEY Tab\n");     // 60; words are case-insensitive
    ASSERT_EQ(s.actions.size(), 8u);
    const std::uint64_t expected[] = {1, 2, 10, 10, 11, 17, 45, 60};
    for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(s.actions[i].frame, expected[i]) << "action " << i;
    EXPECT_EQ(s.last_frame(), 60u);
    EXPECT_EQ(s.actions[7].key, ui::Key::tab);
}

TEST(EventScriptParse, EmptyScriptsAndCommentsAreFine) {
    EXPECT_TRUE(parse_ok("").actions.empty());
    EXPECT_TRUE(parse_ok("\n\n   # nothing\r\n\t\n").actions.empty());
    EXPECT_EQ(parse_ok("frame 0 resize 640 480").actions.at(0).frame, 0u);  // no final newline
}

TEST(EventScriptParse, MalformedLinesAreRefusedWithTheirLineNumber) {
    EXPECT_NE(refused("move 1 1\n\nclik 3 4\n", 3).find("unknown command 'clik'"), std::string::npos);
    EXPECT_NE(refused("move 1 abc\n", 1).find("y 'abc' is not a finite number"), std::string::npos);
    EXPECT_NE(refused("move 1\n", 1).find("missing y"), std::string::npos);
    EXPECT_NE(refused("move nan 1\n", 1).find("not a finite number"), std::string::npos);
    EXPECT_NE(refused("move 1 inf\n", 1).find("not a finite number"), std::string::npos);
    EXPECT_NE(refused("move 1 2 3\n", 1).find("unexpected '3' after move"), std::string::npos);
    EXPECT_NE(refused("click 1 2 sideways\n", 1).find("neither a button"), std::string::npos);
    EXPECT_NE(refused("frame 9 move 1 1\nframe 3 move 1 1\n", 2).find("frame 3 comes before frame 9 of line 1"),
              std::string::npos);
    EXPECT_NE(refused("frame -2 move 1 1\n", 1).find("not a whole number"), std::string::npos);
    EXPECT_NE(refused("frame 2000000 move 1 1\n", 1).find("limit"), std::string::npos);
    EXPECT_NE(refused("frame 4\n", 1).find("missing command"), std::string::npos);
    EXPECT_NE(refused("at -1 move 1 1\n", 1).find("must not be negative"), std::string::npos);
    EXPECT_NE(refused("type \"open\n", 1).find("not closed"), std::string::npos);
    EXPECT_NE(refused("type \"a\\qb\"\n", 1).find("unknown escape"), std::string::npos);
    EXPECT_NE(refused("type \"\\u{D800}\"\n", 1).find("Unicode scalar value"), std::string::npos);
    EXPECT_NE(refused("type \"\xC3\x28\"\n", 1).find("not valid UTF-8"), std::string::npos);
    EXPECT_NE(refused("type\n", 1).find("missing text"), std::string::npos);
    EXPECT_NE(refused("key ctrl+f13\n", 1).find("unknown key 'ctrl+f13'"), std::string::npos);
    EXPECT_NE(refused("key ctrl+\n", 1).find("unknown key"), std::string::npos);
    EXPECT_NE(refused("key +a\n", 1).find("unknown key"), std::string::npos);
    EXPECT_NE(refused("key hyper+a\n", 1).find("unknown key"), std::string::npos);
    EXPECT_NE(refused("resize 0 100\n", 1).find("above 0"), std::string::npos);
    EXPECT_NE(refused("resize 100 99999\n", 1).find("at most 16384"), std::string::npos);
    EXPECT_NE(refused("scale 0\n", 1).find("content scale"), std::string::npos);
    EXPECT_NE(refused("scale 9\n", 1).find("at most 8"), std::string::npos);
    EXPECT_NE(refused("focus sideways\n", 1).find("'in' or 'out'"), std::string::npos);
    EXPECT_NE(refused("gamepad select\n", 1).find("unknown gamepad button"), std::string::npos);
    EXPECT_NE(refused("screenshot\n", 1).find("missing file name"), std::string::npos);
    EXPECT_NE(refused("screenshot \"\"\n", 1).find("empty"), std::string::npos);
    EXPECT_NE(refused("drag 1 1 2 2 0\n", 1).find("at least 1 step"), std::string::npos);
    EXPECT_NE(refused("drag 1 1 2 2 5000\n", 1).find("limit"), std::string::npos);
    EXPECT_NE(refused("click @\n", 1).find("no target name"), std::string::npos);
    EXPECT_NE(refused("click @ok:0.5\n", 1).find("FX,FY"), std::string::npos);
    EXPECT_NE(refused("click @ok:a,b\n", 1).find("FX,FY"), std::string::npos);
    EXPECT_NE(refused("fps 0\n", 1).find("between 1 and 1000"), std::string::npos);
    EXPECT_NE(refused("wait x\n", 1).find("not a whole number"), std::string::npos);
    EXPECT_NE(refused("\"move\" 1 1\n", 1).find("starts with a command"), std::string::npos);
}

// Found by fuzz_event_script: a time whose frame is beyond what llround can
// return (1e30 s) was rounded first, and the out-of-range result converted
// to the frame number (undefined behaviour; UBSan stopped on it).
TEST(EventScriptParse, TimesFarPastTheLastFrameAreRefusedBeforeRounding) {
    for (const char* text : {"at 1e30 click 1 1", "fps 1000\nat 3e38 click 1 1", "at 16666.675 click 1 1"}) {
        const std::string m = refused(text, text[0] == 'f' ? 2 : 1);
        EXPECT_NE(m.find("the time is past frame 1000000"), std::string::npos) << m;
    }
    auto last = parse_event_script("at 16666.66 click 1 1");
    ASSERT_TRUE(last);
    EXPECT_EQ(last->actions[0].frame, 1'000'000u);
}

TEST(EventScriptParse, KeyChordsAndNames) {
    const auto chord = parse_key_chord("Ctrl+Shift+Page_Down");
    ASSERT_TRUE(chord);
    EXPECT_EQ(chord->key, ui::Key::page_down);
    EXPECT_EQ(chord->mods, ui::mod_control | ui::mod_shift);
    EXPECT_EQ(parse_key_chord("delete")->key, ui::Key::delete_key);
    EXPECT_EQ(parse_key_chord("super+alt+f10")->mods, ui::mod_super | ui::mod_alt);
    EXPECT_FALSE(parse_key_chord(""));
    EXPECT_FALSE(parse_key_chord("ctrl"));
    EXPECT_FALSE(parse_key_chord("ctrl++a"));
    // Every key has a name the parser reads back.
    for (int k = 1; k <= static_cast<int>(ui::Key::f12); ++k) {
        const auto key = static_cast<ui::Key>(k);
        const auto back = parse_key_chord(key_name(key));
        ASSERT_TRUE(back) << key_name(key);
        EXPECT_EQ(back->key, key);
    }
    EXPECT_EQ(key_name(ui::Key::unknown), "unknown");
}

TEST(EventScriptLoad, MissingFileAndDirectoryAreNamed) {
    auto missing = load_event_script("no-such-dir/none.script");
    ASSERT_FALSE(missing);
    EXPECT_EQ(missing.error().code, ErrorCode::file_not_found);
    EXPECT_NE(missing.error().message.find("none.script"), std::string::npos);
    auto dir = load_event_script(std::filesystem::temp_directory_path().string());
    ASSERT_FALSE(dir);
    EXPECT_EQ(dir.error().code, ErrorCode::file_unreadable);
}

TEST(EventScriptLoad, MessagesNameTheFile) {
    const auto path = std::filesystem::temp_directory_path() / ("lucid-script-" + std::to_string(::getpid()) + ".script");
    {
        std::ofstream f(path);
        f << "move 1 1\nbogus\n";
    }
    auto s = load_event_script(path.string());
    std::filesystem::remove(path);
    ASSERT_FALSE(s);
    EXPECT_EQ(s.error().message.rfind(path.filename().string() + ":2: unknown command 'bogus'", 0), 0u) << s.error().message;
}

TEST(ScriptPlayer, SendsEachFramesEventsInOrder) {
    const EventScript s = parse_ok(
        "frame 0 resize 300 200\n"
        "frame 0 scale 2\n"
        "click 10 20\n"                 // 1
        "drag 0 0 8 4 2\n"              // 2
        "frame 5 scroll @box -1\n"
        "frame 5 key shift+tab\n"
        "frame 5 type \"a\u00e9\"\n"
        "frame 5 screenshot one.png\n"
        "frame 6 gamepad accept\n"
        "frame 6 focus out\n"
        "frame 6 press @box:0,1 middle alt\n"
        "frame 6 release @box:1,0\n");
    const std::map<std::string, ui::NodeRect, std::less<>> boxes = {{"box", {100, 50, 40, 20}}};
    ScriptPlayer player(s, [&](std::string_view name) -> std::optional<ui::NodeRect> {
        auto it = boxes.find(name);
        return it == boxes.end() ? std::nullopt : std::optional(it->second);
    });
    Recorder rec;
    std::vector<std::string> shots;
    auto frame = [&](std::uint64_t f) {
        rec.lines.clear();
        auto ok = player.play(f, rec.sink(), shots);
        EXPECT_TRUE(ok) << ok.error().message;
        return rec.lines;
    };
    using V = std::vector<std::string>;
    EXPECT_EQ(frame(0), (V{"resize 300 200", "scale 2"}));
    EXPECT_EQ(frame(1), (V{"move 10 20", "down 10 20 b0 m0", "up 10 20 b0 m0"}));
    EXPECT_EQ(frame(2), (V{"move 0 0", "down 0 0 b0 m0", "move 4 2", "move 8 4", "up 8 4 b0 m0"}));
    EXPECT_EQ(frame(3), V{});
    EXPECT_TRUE(shots.empty());
    EXPECT_EQ(frame(5), (V{"move 120 60", "scroll 120 60 0 -1", "key tab down m1", "key tab up m1", "text U+0061",
                           "text U+00E9"}));
    EXPECT_EQ(shots, V{"one.png"});
    EXPECT_FALSE(player.done());
    EXPECT_EQ(frame(6), (V{"pad 4 1", "pad 4 0", "focus 0", "move 100 70", "down 100 70 b2 m4", "move 140 50",
                           "up 140 50 b0 m0"}));
    EXPECT_TRUE(player.done());
    EXPECT_EQ(frame(7), V{});
}

TEST(ScriptPlayer, CatchesUpOnSkippedFrames) {
    const EventScript s = parse_ok("move 1 1\nmove 2 2\nframe 9 move 3 3\n");
    ScriptPlayer player(s, {});
    Recorder rec;
    std::vector<std::string> shots;
    ASSERT_TRUE(player.play(9, rec.sink(), shots));
    EXPECT_EQ(rec.lines, (std::vector<std::string>{"move 1 1", "move 2 2", "move 3 3"}));
    EXPECT_TRUE(player.done());
}

// Double clicks are counted on the script's clock (frames at its fps), as
// the GLFW adapter counts them on glfwGetTime.
TEST(ScriptPlayer, CountsDoubleAndTripleClicksOnTheScriptsClock) {
    const EventScript s = parse_ok(
        "click 5 5\nclick 5 5\nclick 6 5\nclick 6 5\n"  // frames 1-4: 1, 2, 3, then a new sequence
        "wait 30\nclick 6 5\n"                            // frame 35: half a second later, single
        "click 20 5\n"                                     // moved 14 units: single
        "fps 4\nclick 20 5\nclick 20 5\n"                // 0.25 s apart at 4 fps: then 0.5 s: double, triple
        "focus out\nclick 20 5\n");                       // focus loss starts afresh
    ASSERT_EQ(s.actions.size(), 10u);
    EXPECT_NEAR(s.actions[4].seconds, 35.0 / 60.0, 1e-12);
    EXPECT_NEAR(s.actions[6].seconds, 36.0 / 60.0 + 1.0 / 4.0, 1e-12);
    ScriptPlayer player(s, {});
    std::vector<int> downs, ups;
    std::vector<std::string> shots;
    const EventSink sink = [&](const ui::Event& e) {
        if (auto* b = std::get_if<ui::PointerButtonEvent>(&e)) (b->pressed ? downs : ups).push_back(b->clicks);
    };
    ASSERT_TRUE(player.play(100, sink, shots));
    EXPECT_EQ(downs, (std::vector<int>{1, 2, 3, 1, 1, 1, 2, 3, 1}));
    EXPECT_EQ(ups, downs);  // a release reports its press's count
}

TEST(ScriptPlayer, AnUnknownTargetStopsWithItsLine) {
    const EventScript s = parse_ok("move 1 1\nclick @missing\nmove 2 2\n");
    ScriptPlayer player(s, [](std::string_view) { return std::nullopt; });
    Recorder rec;
    std::vector<std::string> shots;
    auto ok = player.play(10, rec.sink(), shots);
    ASSERT_FALSE(ok);
    EXPECT_NE(ok.error().message.find("line 2: no target named 'missing'"), std::string::npos) << ok.error().message;
    EXPECT_EQ(rec.lines, std::vector<std::string>{"move 1 1"});  // what came before was sent
}

// A script drives a real checkbox through a Context, frame by frame, with
// its target found from the last frame's layout.
TEST(ScriptPlayer, DrivesAWidgetThroughTheContext) {
    test::WidgetHarness h;
    auto& box = h.ctx.make<Checkbox>(h.ctx.root(), "Shadows");
    int changes = 0;
    box.on_change = [&](bool) { ++changes; };
    const EventScript s = parse_ok("click @shadows\nkey space\nclick @shadows:0.1,0.5\n");
    ScriptPlayer player(s, [&](std::string_view name) -> std::optional<ui::NodeRect> {
        if (name != "shadows") return std::nullopt;
        return h.box(box.node());
    });
    std::vector<std::string> shots;
    for (std::uint64_t f = 0; f <= s.last_frame(); ++f) {
        auto ok = player.play(f, [&](const ui::Event& e) { h.ctx.handle(e); }, shots);
        ASSERT_TRUE(ok) << ok.error().message;
        if (f == 1) {
            EXPECT_TRUE(box.checked());
        } else if (f == 2) {
            EXPECT_FALSE(box.checked());  // Space, with the focus the click gave it
        }
        h.frame();
    }
    EXPECT_TRUE(box.checked());
    EXPECT_EQ(changes, 3);
    EXPECT_TRUE(player.done());
}
