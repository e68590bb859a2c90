// ImageView: an entry of the image atlas (lucid/gfx/image_atlas.hpp), an icon or a
// picture, drawn at a given size with a tint (white: as stored; an icon
// drawn in white can take any colour, e.g. the theme's text colour). A
// disabled one is drawn at half its tint's alpha.
#pragma once

#include <lucid/export.hpp>

#include <lucid/gfx/image_atlas.hpp>
#include <lucid/widgets/widget.hpp>

namespace lucid::widgets {

class LUCID_API ImageView : public Widget {
public:
    // Drawn at the entry's own size in logical units; an empty entry draws nothing.
    ImageView(Context& ctx, ui::NodeId parent, const ImageEntry& image, Rgba8 tint = {255, 255, 255, 255});

    const ImageEntry& image() const { return image_; }
    Rgba8 tint() const { return tint_; }
    // invalid_argument for an empty entry (no pixels).
    Status set_image(const ImageEntry& image);
    void set_tint(Rgba8 tint);
    // invalid_argument unless both are finite and not negative.
    Status set_size(float width, float height);

    void apply_style() override;

private:
    ImageEntry image_;
    Rgba8 tint_;
};

}  // namespace lucid::widgets
