// A small software renderer for documentation pictures of bodies and seats:
// triangle meshes and line segments, drawn orthographically into a PNG with
// two panels (front view, left-side view). It needs only zlib (for the PNG's
// deflate stream), so the apps make pictures without an image library.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace seat_app {

// A mesh to draw; the arrays are borrowed, not copied, and must outlive the call.
struct RenderMesh {
  const double* positions = nullptr;  // V x 3, metres; frame: right-handed, Z up,
                                      // the person faces -X, person's left at -Y
  size_t vertex_count = 0;
  const uint32_t* triangles = nullptr;  // T x 3, 0-based, counter-clockwise seen from outside
  size_t triangle_count = 0;
  uint8_t rgb[3] = {200, 170, 140};  // base colour, Lambert-shaded
  // Optional V x 3 colours, blended across each triangle and Lambert-shaded
  // like rgb, which they replace; back faces stay magenta.
  const uint8_t* vertex_rgb = nullptr;
  // A surface with no inside (a seat's quads): its back faces are shaded like
  // its front instead of being flagged magenta.
  bool two_sided = false;
};

// A line drawn on top of everything (no depth test), e.g. a skeleton bone.
struct RenderSegment {
  double a[3], b[3];
  uint8_t rgb[3];
};

struct RenderOptions {
  int panel_width = 300;        // pixels per panel; the image is 2 * panel_width wide
  int height = 300;             // pixels
  bool draw_floor = true;       // brown line at z = 0 (z = 0 is then always inside the fit)
  const char* title = nullptr;  // drawn top-left in a 5x7 font; nullptr or "" for none
  // Segments hidden behind meshes are not drawn (a surface's edges, where the
  // default on-top drawing would show the edges of its far side through the body).
  bool segments_depth_tested = false;
};

// Writes a PNG of two orthographic panels side by side at one common scale,
// both proper (un-mirrored) views:
//   left panel  = front view (camera at -X looking towards +X, Z up: image right = -Y);
//   right panel = view from the person's left side (camera at -Y looking towards +Y:
//                 image right = +X).
// Everything (all mesh vertices and segment end points) is fitted into the panels
// with a small margin. Z-buffered, per-triangle Lambert shading with a fixed light
// from the camera side plus ambient; triangles facing away from the camera are drawn
// magenta so inverted geometry is visible. Light grey background.
// Returns false and sets *error (if error is not null) on failure: nothing to draw,
// null arrays, out-of-range indices, non-finite coordinates, bad sizes, I/O errors.
// *error is left untouched on success. Never throws, never prints.
bool render_png(const std::string& path, const std::vector<RenderMesh>& meshes,
                const std::vector<RenderSegment>& segments, const RenderOptions& options,
                std::string* error);

// An 8-bit RGB image, rows top to bottom: rgb.size() == width * height * 3.
struct RenderedImage {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
};

// render_png without the file: the same two panels into *image, for callers
// that compose several renderings into one picture. Same error contract.
bool render_image(const std::vector<RenderMesh>& meshes, const std::vector<RenderSegment>& segments,
                  const RenderOptions& options, RenderedImage* image, std::string* error);

// Minimal PNG encoder: 8-bit RGB, rows top to bottom, rgb.size() == width * height * 3,
// deflated by zlib. Same error contract as above.
bool write_png_rgb(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb,
                   std::string* error);

}  // namespace seat_app
