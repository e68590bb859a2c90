// White-on-transparent icons, drawn by code into the image atlas (tinted
// by whoever draws them): a node's kind (group, mesh, light, camera) and an
// info mark. side x side pixels.
#pragma once

#include <lucid/gfx/image_atlas.hpp>
#include <lucid/text/error.hpp>

namespace lucid::inspector {

struct Icons {
    ImageEntry by_kind[4];  // group (an empty node), mesh, light, camera
    ImageEntry info;
};
Result<Icons> make_icons(ImageAtlas& atlas, int side);

}  // namespace lucid::inspector
