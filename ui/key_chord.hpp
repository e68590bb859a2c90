// Key chords by name, as scripts and menu labels write them: "ctrl+shift+z",
// "Ctrl+Q", "F10", "shift+tab" (case-insensitive; modifiers ctrl or control,
// shift, alt, super, joined by '+', then one key name).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "ui/event.hpp"

namespace lucid::ui {

struct KeyChord {
    Key key = Key::unknown;
    Modifiers mods = mod_none;
};

std::optional<KeyChord> parse_key_chord(std::string_view text);  // nullopt when malformed
std::optional<Modifiers> parse_modifiers(std::string_view text);  // "shift+ctrl": modifiers only
std::string_view key_name(Key key);                               // "page_down"; "unknown" for Key::unknown
std::string key_name_list();                                      // every key name, for messages

}  // namespace lucid::ui
