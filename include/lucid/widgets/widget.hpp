// Widget: the base of every widget. A widget owns one root node (and
// whatever nodes it builds under it), appended to a parent node at
// construction; it is an EventHandler attached to that root, so the
// InputRouter delivers its events. Destroying a widget destroys its nodes.
// Styles come from the Context's Theme, with per-widget colour overrides;
// apply_style() re-reads them (theme switch, override, enabled/disabled,
// hover/press/focus changes).
#pragma once

#include <lucid/export.hpp>

#include <array>
#include <optional>

#include <lucid/ui/input_router.hpp>
#include <lucid/ui/theme.hpp>
#include <lucid/widgets/context.hpp>

namespace lucid::widgets {

class LUCID_API Widget : public ui::EventHandler {
public:
    Widget(Context& ctx, ui::NodeId parent);
    ~Widget() override;
    Widget(const Widget&) = delete;
    Widget& operator=(const Widget&) = delete;

    ui::NodeId node() const { return node_; }
    Context& context() const { return ctx_; }

    void override_color(ui::ColorRole role, Rgba8 color);
    void clear_overrides();
    Rgba8 color(ui::ColorRole role) const;  // the override, or the theme's

    void set_enabled(bool enabled);
    bool enabled() const { return enabled_; }
    Status set_visible(bool visible) { return tree().set_visible(node_, visible); }

    bool hovered() const { return hovered_; }
    bool pressed() const { return pressed_; }
    bool focused() const { return focused_; }

    // Re-reads theme and state into the nodes. Called by the base whenever
    // any of them changes; widgets override it to restyle their nodes.
    virtual void apply_style() {}
    // After a layout, before paint, for widgets that called
    // Context::observe_layout: rects are current, absolute positions are not.
    virtual void after_layout() {}

    // EventHandler: state tracking (subclasses that override these call the base).
    void on_hover(bool hovered) override;
    void on_press(bool pressed) override;
    void on_focus(bool focused) override;

protected:
    ui::NodeTree& tree() const { return ctx_.tree(); }
    const ui::Theme& theme() const { return ctx_.theme(); }
    // A new node appended to `parent` (the widget's own nodes; destroyed with its root).
    ui::NodeId add_node(ui::NodeId parent);
    // Sets a text node's font chain, size and coverage adjustment from a theme role.
    void set_font_role(ui::NodeId text_node, ui::FontRoleName role);
    // The box style most controls share: fill by state, border, radius (the
    // theme's control radius unless given: pills and circles pass their own).
    void style_control_box(ui::NodeId box, bool accent = false, std::optional<float> radius = std::nullopt);

private:
    Context& ctx_;
    ui::NodeId node_;
    std::array<std::optional<Rgba8>, ui::color_role_count> overrides_{};
    bool enabled_ = true, hovered_ = false, pressed_ = false, focused_ = false;
};

}  // namespace lucid::widgets
