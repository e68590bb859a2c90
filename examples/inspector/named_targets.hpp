// Names for the boxes a script clicks and a test looks at ("props.shadows"),
// and where each is on screen in the last frame: its box cut to the clip it
// was drawn under and to the window, or nothing when it is hidden, scrolled
// away or not drawn yet. The same boxes go to --dump-layout, so tests find
// widgets from the layout itself instead of from coordinates they guess.
#pragma once

#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <lucid/ui/node_tree.hpp>

namespace lucid::inspector {

class NamedTargets {
public:
    explicit NamedTargets(const ui::NodeTree& tree) : tree_(tree) {}

    void add(std::string name, ui::NodeId node);  // a name given twice keeps the last node
    // A node that changes (a virtualized list's row slot): asked at each lookup.
    void add(std::string name, std::function<ui::NodeId()> node);
    // Absolute box in logical units, as visible in the last frame.
    std::optional<ui::NodeRect> on_screen(std::string_view name) const;
    // "name x y width height" per target on screen, in the order added,
    // then the text it shows in quotes (\" \\ \n escaped), when it shows
    // any: the texts of its visible nodes in tree order, joined by spaces
    // (a combo box: "Default \u25BE").
    // First a line "focus NAME" naming the target whose node is `focused`
    // ("focus -" when none is).
    void dump(std::ostream& out, ui::NodeId focused) const;
    std::size_t size() const { return targets_.size(); }

private:
    std::optional<ui::NodeRect> visible_box(ui::NodeId node) const;
    void append_shown_text(ui::NodeId node, std::string& out) const;

    struct Target {
        std::string name;
        std::function<ui::NodeId()> node;
    };
    const ui::NodeTree& tree_;
    std::vector<Target> targets_;
};

}  // namespace lucid::inspector
