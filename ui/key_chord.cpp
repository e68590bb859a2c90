#include <lucid/ui/key_chord.hpp>

#include <string>

namespace lucid::ui {

namespace {

struct KeyNameEntry {
    std::string_view name;
    Key key;
};
constexpr KeyNameEntry key_names[] = {
    {"tab", Key::tab},           {"enter", Key::enter},         {"escape", Key::escape},
    {"space", Key::space},       {"backspace", Key::backspace}, {"delete", Key::delete_key},
    {"insert", Key::insert},     {"left", Key::left},           {"right", Key::right},
    {"up", Key::up},             {"down", Key::down},           {"home", Key::home},
    {"end", Key::end},           {"page_up", Key::page_up},     {"page_down", Key::page_down},
    {"a", Key::a}, {"b", Key::b}, {"c", Key::c}, {"d", Key::d}, {"e", Key::e}, {"f", Key::f},
    {"g", Key::g}, {"h", Key::h}, {"i", Key::i}, {"j", Key::j}, {"k", Key::k}, {"l", Key::l},
    {"m", Key::m}, {"n", Key::n}, {"o", Key::o}, {"p", Key::p}, {"q", Key::q}, {"r", Key::r},
    {"s", Key::s}, {"t", Key::t}, {"u", Key::u}, {"v", Key::v}, {"w", Key::w}, {"x", Key::x},
    {"y", Key::y}, {"z", Key::z}, {"f1", Key::f1}, {"f2", Key::f2}, {"f3", Key::f3}, {"f4", Key::f4},
    {"f5", Key::f5}, {"f6", Key::f6}, {"f7", Key::f7}, {"f8", Key::f8}, {"f9", Key::f9}, {"f10", Key::f10},
    {"f11", Key::f11}, {"f12", Key::f12},
};

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) {
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    }
    return out;
}

std::optional<Modifiers> modifier_from_name(std::string_view name) {
    if (name == "ctrl" || name == "control") return mod_control;
    if (name == "shift") return mod_shift;
    if (name == "alt") return mod_alt;
    if (name == "super") return mod_super;
    return std::nullopt;
}

}  // namespace

std::optional<Modifiers> parse_modifiers(std::string_view text) {
    const std::string lowered = lower(text);
    std::string_view rest = lowered;
    Modifiers mods = mod_none;
    while (!rest.empty()) {
        const std::size_t plus = rest.find('+');
        const auto m = modifier_from_name(rest.substr(0, plus));
        if (!m) return std::nullopt;
        mods |= *m;
        if (plus == std::string_view::npos) break;
        rest.remove_prefix(plus + 1);
        if (rest.empty()) return std::nullopt;  // a trailing '+'
    }
    return mods;
}

std::optional<KeyChord> parse_key_chord(std::string_view text) {
    const std::string s = lower(text);
    const std::size_t last_plus = s.rfind('+');
    KeyChord chord;
    std::string_view key_part = s;
    if (last_plus != std::string::npos) {
        const auto mods = parse_modifiers(std::string_view(s).substr(0, last_plus));
        if (!mods || last_plus == 0) return std::nullopt;
        chord.mods = *mods;
        key_part = std::string_view(s).substr(last_plus + 1);
    }
    for (const KeyNameEntry& k : key_names) {
        if (k.name == key_part) {
            chord.key = k.key;
            return chord;
        }
    }
    return std::nullopt;
}

std::string_view key_name(Key key) {
    for (const KeyNameEntry& k : key_names) {
        if (k.key == key) return k.name;
    }
    return "unknown";
}

std::string key_name_list() {
    std::string s;
    for (const auto& k : key_names) s += (s.empty() ? "" : ", ") + std::string(k.name);
    return s;
}


}  // namespace lucid::ui
