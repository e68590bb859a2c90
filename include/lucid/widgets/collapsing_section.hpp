// CollapsingSection: a header with a disclosure triangle and a title over a
// body that shows only while the section is open. A click on the header
// toggles it; while the header has focus, Enter/Space toggle, Right opens and
// Left closes. The header takes focus on its own (presses in the body never
// focus it). Children go under body(), which is indented under the title.
#pragma once

#include <lucid/export.hpp>

#include <functional>
#include <memory>
#include <string_view>

#include <lucid/widgets/widget.hpp>

namespace lucid::widgets {

class LUCID_API CollapsingSection : public Widget {
public:
    CollapsingSection(Context& ctx, ui::NodeId parent, std::string_view title, bool open = true);
    ~CollapsingSection() override;

    ui::NodeId body() const { return body_; }  // a column
    ui::NodeId header() const;

    bool is_open() const { return open_; }
    void set_open(bool open);  // does not call on_toggle
    Status set_title(std::string_view title);

    std::function<void(bool open)> on_toggle;  // the user opened or closed it

    void apply_style() override;

private:
    class Header;
    friend class Header;
    void user_set_open(bool open);

    std::unique_ptr<Header> header_;
    ui::NodeId body_;
    bool open_;
};

}  // namespace lucid::widgets
