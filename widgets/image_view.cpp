#include <lucid/widgets/image_view.hpp>

#include <cmath>

namespace lucid::widgets {

ImageView::ImageView(Context& ctx, ui::NodeId parent, const ImageEntry& image, Rgba8 tint)
    : Widget(ctx, parent), image_(image), tint_(tint) {
    (void)set_size(image.rect.width, image.rect.height);
    apply_style();
}

Status ImageView::set_image(const ImageEntry& image) {
    if (image.rect.width == 0 || image.rect.height == 0) {
        return make_error(ErrorCode::invalid_argument, "ImageView: the image entry is empty (no pixels)");
    }
    image_ = image;
    apply_style();
    return Ok{};
}

void ImageView::set_tint(Rgba8 tint) {
    tint_ = tint;
    apply_style();
}

Status ImageView::set_size(float width, float height) {
    if (!std::isfinite(width) || !std::isfinite(height) || width < 0 || height < 0) {
        return make_error(ErrorCode::invalid_argument, "ImageView: the size must be finite and not negative");
    }
    (void)tree().set_width(node(), ui::Size::px(width));
    (void)tree().set_height(node(), ui::Size::px(height));
    return Ok{};
}

void ImageView::apply_style() {
    Rgba8 tint = tint_;
    if (!enabled()) tint.a = static_cast<std::uint8_t>(tint.a / 2);
    // An empty entry (given to the constructor) draws nothing rather than
    // failing the frame.
    const bool empty = image_.rect.width == 0 || image_.rect.height == 0;
    (void)tree().set_image(node(), empty ? nullptr : &image_, tint);
}

}  // namespace lucid::widgets
