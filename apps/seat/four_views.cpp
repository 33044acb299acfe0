#include "four_views.h"

#include <algorithm>
#include <cstdint>

namespace seat_app {
namespace {

// A proper rotation of seat's frame, so that the camera of render_image's
// front panel sees the surface of interest; proper, so no view is mirrored.
using Turn = void (*)(const double* p, double* q);

void unturned(const double* p, double* q) { std::copy(p, p + 3, q); }

// The back, seen from behind: half a turn about Z.
void show_back(const double* p, double* q) {
  q[0] = -p[0];
  q[1] = -p[1];
  q[2] = p[2];
}

// From below, with the body's front (-X) at the top of the picture.
void show_underside(const double* p, double* q) {
  q[0] = p[2];
  q[1] = p[1];
  q[2] = -p[0];
}

std::vector<double> turned(const double* p, size_t points, Turn turn) {
  std::vector<double> q(3 * points);
  for (size_t i = 0; i < points; ++i) turn(p + 3 * i, &q[3 * i]);
  return q;
}

// One rendering of the turned scene; the turned positions live in `storage`.
bool render_turned(const std::vector<RenderMesh>& meshes,
                   const std::vector<RenderSegment>& segments, Turn turn, RenderOptions options,
                   const std::string& title, bool floor, RenderedImage* image, std::string* error) {
  std::vector<std::vector<double>> storage;
  std::vector<RenderMesh> turned_meshes = meshes;
  for (RenderMesh& mesh : turned_meshes) {
    storage.push_back(turned(mesh.positions, mesh.vertex_count, turn));
    mesh.positions = storage.back().data();
  }
  std::vector<RenderSegment> turned_segments = segments;
  for (RenderSegment& s : turned_segments) {
    const RenderSegment original = s;
    turn(original.a, s.a);
    turn(original.b, s.b);
  }
  options.title = title.c_str();
  options.draw_floor = floor;
  return render_image(turned_meshes, turned_segments, options, image, error);
}

// Copies the width x height block at (sx, 0) of `from` to (dx, dy) of `to`.
void blit(const RenderedImage& from, int sx, int width, RenderedImage& to, int dx, int dy) {
  for (int y = 0; y < from.height && dy + y < to.height; ++y) {
    const uint8_t* src = &from.rgb[3 * (static_cast<size_t>(y) * from.width + sx)];
    uint8_t* dst = &to.rgb[3 * (static_cast<size_t>(dy + y) * to.width + dx)];
    std::copy(src, src + 3 * static_cast<size_t>(width), dst);
  }
}

void draw_divider_lines(RenderedImage& image, int panel_width, int row_height) {
  for (int x = 0; x < image.width; ++x) {
    uint8_t* p = &image.rgb[3 * (static_cast<size_t>(row_height) * image.width + x)];
    p[0] = p[1] = p[2] = 160;
  }
  for (int y = row_height; y < image.height; ++y) {
    uint8_t* p = &image.rgb[3 * (static_cast<size_t>(y) * image.width + panel_width)];
    p[0] = p[1] = p[2] = 160;
  }
}

}  // namespace

bool write_four_view_png(const std::string& path, const std::string& title,
                         const std::vector<RenderMesh>& meshes,
                         const std::vector<RenderSegment>& segments, const RenderOptions& options,
                         std::string* error) {
  RenderedImage front_and_left, behind, below;
  if (!render_turned(meshes, segments, unturned, options, title, true, &front_and_left, error) ||
      !render_turned(meshes, segments, show_back, options, "from behind", true, &behind, error) ||
      !render_turned(meshes, segments, show_underside, options, "from below  front up", false,
                     &below, error)) {
    return false;
  }
  const int panel = front_and_left.width / 2, row = front_and_left.height;
  RenderedImage picture;
  picture.width = front_and_left.width;
  picture.height = 2 * row;
  picture.rgb.assign(3 * static_cast<size_t>(picture.width) * picture.height, 0);
  blit(front_and_left, 0, picture.width, picture, 0, 0);
  blit(behind, 0, panel, picture, 0, row);
  blit(below, 0, panel, picture, panel, row);
  draw_divider_lines(picture, panel, row);
  return write_png_rgb(path, picture.width, picture.height, picture.rgb, error);
}

}  // namespace seat_app
