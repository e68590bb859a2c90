#include <lucid/widgets/clickable.hpp>

#include <lucid/ui/hit_test.hpp>

namespace lucid::widgets {

bool Clickable::hits(float x, float y) const { return ui::is_in_subtree(tree(), ui::hit_test(tree(), x, y), node()); }

bool Clickable::on_pointer_button(const ui::PointerButtonEvent& e) {
    if (!enabled() || e.button != ui::PointerButton::left) return false;
    // The release reaches us only while we hold the capture.
    if (!e.pressed && hits(e.x, e.y)) activate();
    return true;
}

bool Clickable::on_key(const ui::KeyEvent& e) {
    if (!enabled() || (e.key != ui::Key::enter && e.key != ui::Key::space)) return false;
    // A held key repeats; activating again would flip a checkbox back and forth.
    if (e.pressed && !e.repeat) activate();
    return true;
}

}  // namespace lucid::widgets
