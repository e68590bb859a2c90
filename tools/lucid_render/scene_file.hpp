// lucid-render's scene files (docs/SCENE_FORMAT.md): rects, rounded and
// bordered panels, shadows, images, text and clips, so that every primitive
// can be previewed and golden-tested from the command line. Parsing
// (tools/lucid_render/scene_parser.hpp) needs no GL; drawing does.
#pragma once

#include <string>

#include "tools/lucid_render/scene_description.hpp"
#include "tools/lucid_render/text_render_job.hpp"

namespace lucid {

// Draws a parsed scene headlessly: loads its fonts and images, builds the
// DrawList, renders one frame. Errors are what only loading and drawing
// can tell, named by the font, image or item: "fonts.sans: '/x/y.ttf':
// font table 'head' is missing (it is required)", "items[3]: glyph atlas
// is full: ...".
Result<TextRenderOutput> render_scene(const scene_file::Description& scene, const TextTarget& target = {});

// parse_scene_file, then render_scene.
Result<TextRenderOutput> render_scene_file(const std::string& path, const TextTarget& target = {});

}  // namespace lucid
