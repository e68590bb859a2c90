// Scripted input for headless runs and tests: a text file of input actions,
// one a line, each at a frame (docs/SCRIPT_FORMAT.md has the format), and a
// player that feeds them, frame by frame, into whatever takes ui::Events
// (a widgets::Context, usually). Points are logical coordinates or named
// targets ("@name": the centre of a box the application names), so scripts
// survive layout changes. Everything malformed is refused with its line.
#pragma once

#include <lucid/export.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <lucid/text/error.hpp>
#include <lucid/ui/click_counter.hpp>
#include <lucid/ui/event.hpp>
#include <lucid/ui/key_chord.hpp>
#include <lucid/ui/node_tree.hpp>

namespace lucid::widgets {

// A place: logical coordinates, or a fraction of a named target's box.
struct ScriptPoint {
    std::string target;  // empty: (x, y) are logical coordinates
    float x = 0, y = 0;  // with a target: fractions of its box, (0.5, 0.5) its centre
};

enum class ScriptCommand : std::uint8_t {
    move, press, release, click, drag, scroll,
    key, key_down, key_up, type,
    resize, scale, focus, gamepad, screenshot,
};

struct ScriptAction {
    ScriptCommand command = ScriptCommand::move;
    int line = 0;                  // 1-based, in the script's text
    std::uint64_t frame = 0;       // delivered before this frame is laid out and drawn
    double seconds = 0;            // the script's clock there (frames / fps), which counts double clicks
    ScriptPoint at, to;            // pointer commands (drag: from `at` to `to`)
    ui::PointerButton button = ui::PointerButton::left;
    int steps = 4;                 // drag: moves between press and release
    float dx = 0, dy = 0;          // scroll, in lines (dy > 0: up)
    ui::Key key = ui::Key::unknown;
    ui::Modifiers mods = ui::mod_none;  // key commands, and pointer buttons
    std::u32string text;           // type
    float width = 0, height = 0;   // resize, logical units
    float scale = 1;               // scale
    bool focused = true;           // focus
    ui::GamepadButton pad = ui::GamepadButton::accept;
    std::string path;              // screenshot: taken after the frame is drawn
};

struct LUCID_API EventScript {
    std::vector<ScriptAction> actions;  // in frame order
    std::uint64_t last_frame() const { return actions.empty() ? 0 : actions.back().frame; }
};

// `source` names the script in messages ("demo.script:4: ...").
LUCID_API Result<EventScript> parse_event_script(std::string_view text, std::string_view source = "script");
LUCID_API Result<EventScript> load_event_script(const std::string& path);

// Key chords ("ctrl+shift+z") are lucid/ui/key_chord.hpp's.
using ui::KeyChord;
using ui::key_name;
using ui::parse_key_chord;

// The box of a named target in the last frame (absolute, logical units).
using TargetLookup = std::function<std::optional<ui::NodeRect>(std::string_view name)>;
using EventSink = std::function<void(const ui::Event&)>;

class LUCID_API ScriptPlayer {
public:
    ScriptPlayer(const EventScript& script, TargetLookup targets);

    // Sends every action due at or before `frame` that has not been sent.
    // Screenshot actions are not events: their paths are appended to
    // `screenshots`, for the caller to take once this frame is drawn. A
    // target the application does not know (or has not laid out) is an
    // error naming the line; the actions before it were sent.
    Status play(std::uint64_t frame, const EventSink& sink, std::vector<std::string>& screenshots);
    bool done() const { return next_ >= script_.actions.size(); }

private:
    Result<std::pair<float, float>> resolve(const ScriptAction& a, const ScriptPoint& p) const;
    Status send(const ScriptAction& a, const EventSink& sink, std::vector<std::string>& screenshots);

    const EventScript& script_;
    TargetLookup targets_;
    ui::ClickCounter clicks_;  // as a platform adapter counts them, on the script's clock
    std::size_t next_ = 0;
};

}  // namespace lucid::widgets
