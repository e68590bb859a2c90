#include <lucid/widgets/context.hpp>

#include <algorithm>
#include <cmath>

#include <lucid/widgets/widget.hpp>

namespace lucid::widgets {

Context::Context(ContextDesc desc)
    : theme_(desc.theme), font_chains_(std::move(desc.font_chains)),
      platform_(desc.platform ? desc.platform : &memory_platform_) {
    ui_.set_font_roles(font_chains_);
    input_.set_platform(platform_);
    // By index: an observer may create widgets that observe too.
    ui_.set_after_layout([this] {
        for (std::size_t k = 0; k < layout_observers_.size(); ++k) layout_observers_[k]->after_layout();
    });
}

Context::~Context() {
    // Children before parents: their nodes are still valid when they detach.
    while (!owned_.empty()) owned_.pop_back();
}

void Context::set_theme(const ui::Theme& theme) {
    theme_ = theme;
    for (Widget* w : widgets_) w->apply_style();
}

Status Context::set_viewport(float width, float height) { return ui_.set_viewport(width, height); }

bool Context::handle(const ui::Event& event) {
    if (auto* r = std::get_if<ui::Resize>(&event)) {
        (void)ui_.set_viewport(r->width, r->height);  // a bad size keeps the old one
        return false;
    }
    if (auto* s = std::get_if<ui::ContentScale>(&event)) {
        if (std::isfinite(s->scale) && s->scale > 0) scale_ = s->scale;
        return false;
    }
    return input_.handle(event);
}

Result<bool> Context::frame(DrawList& list, GlyphCache& cache) {
    if (list.scale() != scale_) list.set_scale(scale_, true);
    if (list.text_target() != text_target_) list.set_text_target(text_target_);
    return ui_.frame(list, cache);
}

void Context::destroy(Widget& widget) {
    const auto it = std::find_if(owned_.begin(), owned_.end(), [&](const auto& w) { return w.get() == &widget; });
    if (it != owned_.end()) owned_.erase(it);
}

void Context::register_widget(Widget* widget) { widgets_.push_back(widget); }

void Context::unregister_widget(Widget* widget) {
    std::erase(widgets_, widget);
    std::erase(layout_observers_, widget);
}

void Context::observe_layout(Widget* widget) {
    if (std::find(layout_observers_.begin(), layout_observers_.end(), widget) == layout_observers_.end()) {
        layout_observers_.push_back(widget);
    }
}

FontFallback* Context::font_chain(std::uint8_t index) const {
    return index < font_chains_.size() ? font_chains_[index] : nullptr;
}

}  // namespace lucid::widgets
