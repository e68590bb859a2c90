// widgets/: the widget set over the retained core (ui/). A Context holds
// what every widget shares: the Ui (tree, layout, paint), the InputRouter,
// the Theme, the font chains and the Platform (clipboard, cursor). The
// application feeds it events and asks it for frames:
//
//   widgets::Context ctx({ui::Theme::dark(), {&ui_fonts, &code_fonts}, &platform});
//   auto& ok = ctx.make<widgets::Button>(ctx.root(), "OK");
//   ok.on_click = [] { ... };
//   for (;;) { glfwWaitEvents(); /* adapter calls ctx.handle(e): true = the UI's */
//              if (*ctx.frame(list, cache)) (void)renderer.render(list, atlas, {width, height}); }
#pragma once

#include <lucid/export.hpp>

#include <memory>
#include <vector>

#include <lucid/gfx/draw_list.hpp>
#include <lucid/text/font_fallback.hpp>
#include <lucid/text/glyph_cache.hpp>
#include <lucid/ui/input_router.hpp>
#include <lucid/ui/platform.hpp>
#include <lucid/ui/theme.hpp>
#include <lucid/ui/ui.hpp>

namespace lucid::widgets {

class Widget;

struct LUCID_API ContextDesc {
    ui::Theme theme = ui::Theme::dark();
    // Fallback chains indexed by FontRole::font: [ui_font_chain], [code_font_chain].
    std::vector<FontFallback*> font_chains;
    ui::Platform* platform = nullptr;  // null: an in-memory clipboard (ui::MemoryPlatform)
};

class LUCID_API Context {
public:
    explicit Context(ContextDesc desc);
    ~Context();  // destroys the widgets it owns first
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    ui::Ui& ui() { return ui_; }
    ui::NodeTree& tree() { return ui_.tree(); }
    ui::InputRouter& input() { return input_; }
    ui::Platform& platform() { return *platform_; }
    ui::NodeId root() const { return ui_.tree().root(); }

    const ui::Theme& theme() const { return theme_; }
    void set_theme(const ui::Theme& theme);  // restyles every widget (paint only, unless sizes changed)

    // Resize sets the viewport, ContentScale the DrawList's scale (neither
    // is consumed: the game needs them too); the rest goes to the
    // InputRouter. Returns whether the UI consumed the event: the game
    // ignores a consumed event (lucid/ui/input_router.hpp says exactly which).
    bool handle(const ui::Event& event);
    // Dear ImGui's WantCaptureMouse / WantCaptureKeyboard, asked once per
    // frame by a game that polls its input rather than reading handle():
    // wants_mouse while the pointer is over a window, panel or widget (not
    // over bare root space), while a press that started on the UI is held
    // (a slider dragged off itself), or while a popup is open; never during
    // a drag that started on the game's space. wants_keyboard while a text
    // widget has focus or a popup or menu is open.
    bool wants_mouse() const { return input_.wants_mouse(); }
    bool wants_keyboard() const { return input_.wants_keyboard(); }
    float content_scale() const { return scale_; }
    Status set_viewport(float width, float height);
    // Where the UI's text lands (lucid/gfx/subpixel_order.hpp): the display's
    // stripe order (system_subpixel_order() reads fontconfig's), and whether
    // the target is transparent under the text or transformed afterwards.
    // All text repaints for it in the next frame.
    void set_text_target(const TextTarget& target) { text_target_ = target; }
    const TextTarget& text_target() const { return text_target_; }

    // Layout and paint what changed into `list` (at the content scale, rects
    // snapped to pixels, text for the text target). false: nothing changed,
    // nothing was touched.
    Result<bool> frame(DrawList& list, GlyphCache& cache);

    // Widgets owned by the context, destroyed with it (or by destroy()).
    template <typename T, typename... Args>
    T& make(Args&&... args) {
        owned_.push_back(std::make_unique<T>(*this, std::forward<Args>(args)...));
        return static_cast<T&>(*owned_.back());
    }
    void destroy(Widget& widget);

    // Widgets whose nodes depend on layout results (scroll ranges, how many
    // rows fit) get Widget::after_layout() in every frame whose layout did
    // work, before paint (ui::Ui::set_after_layout), in the order they asked.
    // A widget stops being called when it is destroyed.
    void observe_layout(Widget* widget);

    // For widgets/widget.cpp.
    void register_widget(Widget* widget);
    void unregister_widget(Widget* widget);
    FontFallback* font_chain(std::uint8_t index) const;

private:
    ui::Ui ui_;
    ui::InputRouter input_{ui_.tree()};
    ui::Theme theme_;
    std::vector<FontFallback*> font_chains_;
    ui::MemoryPlatform memory_platform_;
    ui::Platform* platform_;
    std::vector<Widget*> widgets_;                 // every live widget, for restyling
    std::vector<Widget*> layout_observers_;
    std::vector<std::unique_ptr<Widget>> owned_;
    float scale_ = 1;
    TextTarget text_target_{};
};

}  // namespace lucid::widgets
