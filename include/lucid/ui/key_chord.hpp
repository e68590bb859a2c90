// Key chords by name, as scripts and menu labels write them: "ctrl+shift+z",
// "Ctrl+Q", "F10", "shift+tab" (case-insensitive; modifiers ctrl or control,
// shift, alt, super, joined by '+', then one key name).
#pragma once

#include <lucid/export.hpp>

#include <optional>
#include <string>
#include <string_view>

#include <lucid/ui/event.hpp>

namespace lucid::ui {

struct KeyChord {
    Key key = Key::unknown;
    Modifiers mods = mod_none;
};

LUCID_API std::optional<KeyChord> parse_key_chord(std::string_view text);  // nullopt when malformed
LUCID_API std::optional<Modifiers> parse_modifiers(std::string_view text);  // "shift+ctrl": modifiers only
LUCID_API std::string_view key_name(Key key);                               // "page_down"; "unknown" for Key::unknown
LUCID_API std::string key_name_list();                                      // every key name, for messages

}  // namespace lucid::ui
