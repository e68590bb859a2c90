// Button: a text button. The accent style marks the main action of a form.
// on_click runs when a press is released over the button, or on Enter/Space
// while it has focus (lucid/widgets/clickable.hpp).
#pragma once

#include <lucid/export.hpp>

#include <functional>
#include <string_view>

#include <lucid/widgets/clickable.hpp>

namespace lucid::widgets {

class LUCID_API Button : public Clickable {
public:
    Button(Context& ctx, ui::NodeId parent, std::string_view text, bool accent = false);

    // Invalid UTF-8 shows as U+FFFD, as in every text node.
    void set_text(std::string_view text);
    void set_accent(bool accent);
    bool accent() const { return accent_; }
    ui::NodeId label_node() const { return label_; }

    std::function<void()> on_click;

    void apply_style() override;

protected:
    void activate() override;

private:
    ui::NodeId label_;
    bool accent_;
};

}  // namespace lucid::widgets
