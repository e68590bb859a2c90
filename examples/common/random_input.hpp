// Seeded random input for soak runs (lucid-hud --soak, lucid-inspector
// --soak): each frame a plausible mix of the toolkit's own events, as a
// person with a mouse, a keyboard and a gamepad might make them, plus the
// program-level actions a window system does not send (theme switches).
// The stream depends on the seed and the description only, never on what
// the program does with it: the same seed gives the same events on every
// machine (the generator and every mapping to a range are spelled out here,
// no std::*_distribution, whose results differ between standard libraries).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <lucid/ui/event.hpp>

namespace lucid::examples {

struct RandomInputDesc {
    float width = 160, height = 120;        // the window as it opens, logical units
    // Resizes: mostly from half to twice the opening size on each side, so
    // that a soak at a small size stays cheap per frame; one in twenty tiny
    // (1 to 16), one in ten large (4.5 to 6 times the opening size) for 1 to
    // 10 frames, then restored.
    int themes = 0;                         // themes the program can switch between (0: none)
    bool content_scale = true;              // now and then a ContentScale of 1 (mostly), 1.5 or 2
};

// What one frame brings.
struct RandomFrame {
    std::vector<ui::Event> events;  // in order
    int theme = -1;                 // >= 0: switch to this theme (of desc.themes) before the events
};

// How many events of each kind the stream has produced, for the summary.
struct RandomInputCounts {
    std::uint64_t moves = 0, presses = 0, releases = 0, scrolls = 0, keys = 0, shortcuts = 0, text = 0,
                  resizes = 0, scales = 0, focus = 0, gamepad = 0, themes = 0;
    std::uint64_t events() const {
        return moves + presses + releases + scrolls + keys + text + resizes + scales + focus + gamepad;
    }
};

class RandomInput {
public:
    RandomInput(std::uint64_t seed, const RandomInputDesc& desc);

    // This frame's events into `out` (cleared first).
    void next(RandomFrame& out);

    float width() const { return width_; }    // the window after the last Resize, logical units
    float height() const { return height_; }
    float scale() const { return scale_; }
    const RandomInputCounts& counts() const { return counts_; }
    // A digest (FNV-1a) of every event so far: two runs saw the same input
    // exactly when their digests are equal.
    std::uint64_t digest() const { return digest_; }

private:
    std::uint64_t bits();                  // splitmix64
    std::uint32_t below(std::uint32_t n);  // uniform in [0, n), n >= 1
    bool chance(std::uint32_t per_10000);
    float between(float lo, float hi);
    void push(RandomFrame& out, const ui::Event& e);
    void pointer(RandomFrame& out);
    void key(RandomFrame& out);
    void text(RandomFrame& out);

    RandomInputDesc desc_;
    std::uint64_t state_;
    float width_, height_, scale_ = 1;
    float x_, y_;                  // the pointer
    bool down_ = false;            // a button is held (a drag while the pointer moves)
    ui::PointerButton held_ = ui::PointerButton::left;
    ui::Modifiers held_mods_ = ui::mod_none;
    std::uint8_t clicks_ = 0;      // presses in a row at one place (double, triple click)
    std::uint32_t restore_in_ = 0; // frames until a large size goes back to restore_w_ x restore_h_
    float restore_w_ = 0, restore_h_ = 0;
    RandomInputCounts counts_;
    std::uint64_t digest_ = 0xcbf29ce484222325ull;
};

// One line describing an event ("key ctrl+z down"), for tests and digests.
std::string describe(const ui::Event& e);

}  // namespace lucid::examples
