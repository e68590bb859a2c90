// lucid-render's scene files: a small JSON description of rects, rounded
// and bordered panels, shadows, images, text and clips, so that every
// primitive can be previewed and golden-tested from the command line. The
// format is documented in docs/SCENE_FORMAT.md.
#pragma once

#include <string>

#include "tools/lucid_render/text_render_job.hpp"

namespace lucid {

// Renders the scene file headlessly. Errors name the JSON path of the
// offending value, e.g. "items[2].radius: expected a number or 4 numbers".
Result<TextRenderOutput> render_scene_file(const std::string& path);

}  // namespace lucid
