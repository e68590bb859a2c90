// Tooltip: a short text in a small box on the tooltip layer (above
// everything, unclipped), shown while the pointer is over its target.
//  - No timers: it appears the moment the pointer enters the target, so a
//    frame loop that sleeps until the next event never has to wake for it.
//  - It hides when the pointer leaves, or on a button press or wheel turn
//    over the target; after that it stays hidden until the pointer leaves
//    and comes back.
//  - Placement: just below the target, its left edge at the pointer, kept
//    inside the viewport (above the target when there is no room below; in
//    a window too small for either, over the target).
//    Text wraps at twelve control heights, or the viewport's width.
// attach() puts a hook in the target's place in the InputRouter that passes
// every event on to the target's own handler, so a widget behaves as before.
// A plain node (no handler) works too: it becomes a hover target of its own,
// so the widget around it no longer counts as hovered while the pointer is
// over that node. Destroy or detach a tooltip before its target is
// destroyed, or it stays up if it was showing.
#pragma once

#include <lucid/export.hpp>

#include <string_view>

#include <lucid/widgets/widget.hpp>

namespace lucid::widgets {

class LUCID_API Tooltip : public Widget {
public:
    // Hangs under the context's root node; hidden until attached and hovered.
    Tooltip(Context& ctx, std::string_view text);
    ~Tooltip() override;

    // invalid_argument for a stale node, or one that already has a tooltip.
    // Attaching again moves the tooltip to the new target.
    Status attach(ui::NodeId target);
    void detach();
    ui::NodeId target() const { return target_; }

    void set_text(std::string_view text);  // invalid UTF-8 shows as U+FFFD
    bool shown() const;
    ui::NodeId label_node() const { return label_; }

    void apply_style() override;

private:
    // Stands in for the target's handler: watches hover and presses, passes
    // everything on.
    class Hook final : public ui::EventHandler {
    public:
        explicit Hook(Tooltip& tip) : tip_(tip) {}
        ui::EventHandler* inner = nullptr;  // the target's own handler, or null

        bool on_pointer_button(const ui::PointerButtonEvent& e) override;
        void on_pointer_move(const ui::PointerMove& e) override;
        bool on_scroll(const ui::Scroll& e) override;
        bool on_key(const ui::KeyEvent& e) override;
        bool on_text(const ui::TextInput& e) override;
        void on_hover(bool hovered) override;
        void on_press(bool pressed) override;
        void on_focus(bool focused) override;
        void on_dismiss() override;
        bool focusable() const override;
        ui::Cursor cursor() const override;

    private:
        Tooltip& tip_;
    };

    void show();
    void hide();

    Hook hook_{*this};
    ui::NodeId target_{}, label_;
    bool suppressed_ = false;  // pressed while hovered: hidden until the pointer leaves
};

}  // namespace lucid::widgets
