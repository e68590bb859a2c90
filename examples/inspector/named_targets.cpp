#include "examples/inspector/named_targets.hpp"

#include <algorithm>
#include <cstdio>

namespace lucid::inspector {

void NamedTargets::add(std::string name, ui::NodeId node) {
    add(std::move(name), [node] { return node; });
}

void NamedTargets::add(std::string name, std::function<ui::NodeId()> node) {
    for (Target& t : targets_) {
        if (t.name == name) {
            t.node = std::move(node);
            return;
        }
    }
    targets_.push_back({std::move(name), std::move(node)});
}

std::optional<ui::NodeRect> NamedTargets::visible_box(ui::NodeId node) const {
    const ui::Node* n = tree_.get(node);
    if (!n || n->paint_count == 0) return std::nullopt;  // never drawn: no position yet
    // A hidden ancestor hides it; paint does not visit it, so its recorded
    // position would be stale.
    for (ui::NodeId at = node; tree_.valid(at);) {
        const ui::Node* a = tree_.get(at);
        if (!a->layout.visible) return std::nullopt;
        auto parent = tree_.parent(at);
        if (!parent) return std::nullopt;
        if (*parent == ui::NodeId{}) {
            if (at != tree_.root()) return std::nullopt;  // detached
            break;
        }
        at = *parent;
    }
    const ui::Node* root = tree_.get(tree_.root());
    const double x0 = std::max({n->abs_x, n->clip_x0, 0.0});
    const double y0 = std::max({n->abs_y, n->clip_y0, 0.0});
    const double x1 = std::min({n->abs_x + n->rect.width, n->clip_x1, double(root->rect.width)});
    const double y1 = std::min({n->abs_y + n->rect.height, n->clip_y1, double(root->rect.height)});
    if (x1 <= x0 || y1 <= y0) return std::nullopt;
    return ui::NodeRect{float(x0), float(y0), float(x1 - x0), float(y1 - y0)};
}

std::optional<ui::NodeRect> NamedTargets::on_screen(std::string_view name) const {
    for (const Target& t : targets_) {
        if (t.name == name) return visible_box(t.node());
    }
    return std::nullopt;
}

void NamedTargets::append_shown_text(ui::NodeId node, std::string& out) const {
    const ui::Node* n = tree_.get(node);
    if (!n || !n->layout.visible) return;
    if (!n->text.empty()) {
        if (!out.empty()) out += ' ';
        out += n->text;
    }
    std::vector<ui::NodeId> children;
    (void)tree_.children(node, children);
    for (ui::NodeId c : children) append_shown_text(c, out);
}

void NamedTargets::dump(std::ostream& out, ui::NodeId focused) const {
    const auto focus = std::find_if(targets_.begin(), targets_.end(), [&](const Target& t) { return t.node() == focused; });
    out << "focus " << (focus == targets_.end() || focused == ui::NodeId{} ? std::string("-") : focus->name) << '\n';
    char numbers[64];
    for (const Target& t : targets_) {
        const ui::NodeId node = t.node();
        const auto box = visible_box(node);
        if (!box) continue;
        std::snprintf(numbers, sizeof numbers, " %.2f %.2f %.2f %.2f", box->x, box->y, box->width, box->height);
        out << t.name << numbers;
        std::string text;
        append_shown_text(node, text);
        if (!text.empty()) {
            out << " \"";
            for (char c : text) {
                if (c == '"' || c == '\\') out << '\\' << c;
                else if (c == '\n') out << "\\n";
                else out << c;
            }
            out << '"';
        }
        out << '\n';
    }
}

}  // namespace lucid::inspector
