// The four-view picture of `seat pressure --png` and `seat generate --png`:
// front and left side (render_image's two panels) on top, then from behind
// and from below, where a seated body's load and its seat lie.
#pragma once

#include <string>
#include <vector>

#include "render_png.h"

namespace seat_app {

// Draws the meshes and segments (seat's frame: metres, Z up, facing -X) in
// the four views; `options` sets the panel size and whether segments are
// depth-tested (the title and floor are per view). False with *error set.
bool write_four_view_png(const std::string& path, const std::string& title,
                         const std::vector<RenderMesh>& meshes,
                         const std::vector<RenderSegment>& segments, const RenderOptions& options,
                         std::string* error);

}  // namespace seat_app
