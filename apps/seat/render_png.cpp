#include "render_png.h"

#include "atomic_file.h"

#include <zlib.h>

#include <stdexcept>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <fstream>
#include <limits>
#include <utility>

namespace seat_app {
namespace {

// ---------------------------------------------------------------------------
// Errors. Both public functions promise never to throw, so even building the
// message is guarded (std::string can throw std::bad_alloc).

void set_error(std::string* error, const char* where, const std::string& what) noexcept {
  if (!error) return;
  try {
    *error = std::string(where) + ": " + what;
  } catch (...) {
  }
}

// ---------------------------------------------------------------------------
// PNG encoding (https://www.w3.org/TR/png/): signature, IHDR, IDAT*, IEND.

const std::array<uint32_t, 256>& crc_table() {
  // Reflected CRC-32 (polynomial 0xEDB88320), as PNG and zlib use it; built once.
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t n = 0; n < 256; ++n) {
      uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  return table;
}

// Continues a CRC: start with crc = 0, feed consecutive pieces.
uint32_t crc32_update(uint32_t crc, const uint8_t* data, size_t size) {
  const std::array<uint32_t, 256>& table = crc_table();
  uint32_t c = crc ^ 0xFFFFFFFFu;
  for (size_t i = 0; i < size; ++i) c = table[(c ^ data[i]) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

void put_u32_be(std::vector<uint8_t>& out, uint32_t v) {
  out.push_back(static_cast<uint8_t>(v >> 24));
  out.push_back(static_cast<uint8_t>(v >> 16));
  out.push_back(static_cast<uint8_t>(v >> 8));
  out.push_back(static_cast<uint8_t>(v));
}

// Length, type, data, CRC over type + data.
void append_chunk(std::vector<uint8_t>& out, const char* type, const uint8_t* data, size_t size) {
  put_u32_be(out, static_cast<uint32_t>(size));
  const size_t type_at = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data, data + size);
  put_u32_be(out, crc32_update(0, out.data() + type_at, 4 + size));
}

// The image data as a zlib stream (RFC 1950), compressed by zlib itself: the
// pictures are mostly flat background, which deflate shrinks about twentyfold.
std::vector<uint8_t> zlib_compress(const std::vector<uint8_t>& raw) {
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<uint8_t> z(size);
  if (compress2(z.data(), &size, raw.data(), static_cast<uLong>(raw.size()), 9) != Z_OK) {
    throw std::runtime_error("zlib could not compress the image");
  }
  z.resize(size);
  return z;
}

std::vector<uint8_t> encode_png(int width, int height, const std::vector<uint8_t>& rgb) {
  const size_t row_bytes = static_cast<size_t>(width) * 3;
  std::vector<uint8_t> raw;
  raw.reserve((row_bytes + 1) * static_cast<size_t>(height));
  for (int y = 0; y < height; ++y) {
    raw.push_back(0);  // filter type 0 (None): flat colours compress well without one
    const auto row = rgb.begin() + static_cast<std::ptrdiff_t>(row_bytes * static_cast<size_t>(y));
    raw.insert(raw.end(), row, row + static_cast<std::ptrdiff_t>(row_bytes));
  }
  const std::vector<uint8_t> z = zlib_compress(raw);
  raw = std::vector<uint8_t>();  // release early: the image can be large

  std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  png.reserve(z.size() + z.size() / (1u << 20) * 12 + 64);
  std::vector<uint8_t> ihdr;
  put_u32_be(ihdr, static_cast<uint32_t>(width));
  put_u32_be(ihdr, static_cast<uint32_t>(height));
  // Bit depth 8, colour type 2 (RGB), compression 0, filter method 0, no interlace.
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});
  append_chunk(png, "IHDR", ihdr.data(), ihdr.size());
  // Several IDAT chunks are legal and keep each chunk far below the 2^31 length limit.
  constexpr size_t kMaxIdat = size_t{1} << 20;
  for (size_t pos = 0; pos < z.size(); pos += kMaxIdat) {
    append_chunk(png, "IDAT", z.data() + pos, std::min(kMaxIdat, z.size() - pos));
  }
  append_chunk(png, "IEND", nullptr, 0);
  return png;
}

// Written whole or not at all (atomic_file.h).
bool write_file(const std::string& path, const std::vector<uint8_t>& bytes, const char* where,
                std::string* error) {
  std::string why;
  if (write_file_atomically(path, bytes.data(), bytes.size(), &why)) return true;
  set_error(error, where, why);
  return false;
}

// ---------------------------------------------------------------------------
// Small vector maths.

struct Vec3 {
  double x, y, z;
};

Vec3 load(const double* p) { return {p[0], p[1], p[2]}; }
Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Vec3 normalized(Vec3 a) {
  const double n = std::sqrt(dot(a, a));
  return n > 0 ? (1.0 / n) * a : a;
}

bool finite3(const double* p) {
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

struct Bounds {
  Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity()};
  Vec3 hi{-lo.x, -lo.y, -lo.z};

  void add(Vec3 p) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  Vec3 centre() const { return 0.5 * (lo + hi); }
  Vec3 size() const { return hi - lo; }
};

// ---------------------------------------------------------------------------
// Canvas and panels.

struct Rgb {
  uint8_t r, g, b;
};

constexpr Rgb kBackground{225, 225, 225};
constexpr Rgb kBackFace{230, 0, 230};  // magenta: triangle seen from behind
constexpr Rgb kFloor{139, 90, 43};
constexpr Rgb kDivider{160, 160, 160};
constexpr Rgb kText{40, 40, 40};
constexpr double kAmbient = 0.3;  // keeps faces turned from the light readable

// Half-open pixel rectangle used for clipping, so nothing drawn for one panel
// can spill into the other.
struct Rect {
  int x0, y0, x1, y1;
  bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

struct Canvas {
  int width, height;
  std::vector<uint8_t> rgb;
  std::vector<double> depth;  // smaller = closer to the camera

  Canvas(int w, int h)
      : width(w),
        height(h),
        rgb(static_cast<size_t>(w) * static_cast<size_t>(h) * 3),
        depth(static_cast<size_t>(w) * static_cast<size_t>(h),
              std::numeric_limits<double>::infinity()) {
    for (size_t i = 0; i < rgb.size(); i += 3) {
      rgb[i] = kBackground.r;
      rgb[i + 1] = kBackground.g;
      rgb[i + 2] = kBackground.b;
    }
  }
  size_t index(int x, int y) const {
    return static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x);
  }
  void put(int x, int y, Rgb c) {
    uint8_t* p = &rgb[index(x, y) * 3];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
  }
  // Clipped write without depth test (lines, text).
  void plot(const Rect& clip, int x, int y, Rgb c) {
    if (clip.contains(x, y)) put(x, y, c);
  }
  void fill_block(const Rect& clip, int x, int y, int size, Rgb c) {
    for (int dy = 0; dy < size; ++dy)
      for (int dx = 0; dx < size; ++dx) plot(clip, x + dx, y + dy, c);
  }
};

struct ScreenPoint {
  double x, y, depth;  // pixel coordinates (pixel i spans [i, i + 1)), depth along the view
};

// One orthographic view. Up is +Z in both views; right and forward pick the view.
struct Panel {
  Vec3 right, forward;
  Rect rect;
  double scale = 1;                   // pixels per metre, common to both panels
  double u_centre = 0, v_centre = 0;  // world (right, up) coordinates mapped to the pixel centre
  double px_centre_x = 0, px_centre_y = 0;
  Vec3 light{0, 0, 1};  // unit vector towards the light

  ScreenPoint project(Vec3 p) const {
    return {px_centre_x + (dot(p, right) - u_centre) * scale,
            px_centre_y - (p.z - v_centre) * scale,  // image rows grow downwards
            dot(p, forward)};
  }
};

// Light from the camera side, a little above and to the viewer's left, so that
// faces squarely facing the camera are not all the same flat colour as their
// neighbours.
Vec3 camera_light(Vec3 right, Vec3 forward) {
  return normalized(-forward + 0.5 * Vec3{0, 0, 1} - 0.35 * right);
}

Rgb shade(const uint8_t* base, double intensity) {
  auto channel = [intensity](uint8_t v) {
    return static_cast<uint8_t>(std::clamp(std::lround(v * intensity), 0L, 255L));
  };
  return {channel(base[0]), channel(base[1]), channel(base[2])};
}

// ---------------------------------------------------------------------------
// Rasterisation.

// Twice the signed area of (a, b, p); its sign says on which side of a->b p lies.
double edge(const ScreenPoint& a, const ScreenPoint& b, double px, double py) {
  return (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
}

struct PixelRange {
  int first, end;  // half-open
};

// The pixels i in [begin, end) whose centres i + 0.5 lie in [lo, hi]. Clamps
// before converting so far-away coordinates cannot overflow int.
PixelRange centres_within(double lo, double hi, int begin, int end) {
  const double first = std::clamp(std::ceil(lo - 0.5), double(begin), double(end));
  const double last = std::clamp(std::floor(hi - 0.5), double(begin) - 1, double(end) - 1);
  return {static_cast<int>(first), static_cast<int>(last) + 1};
}

// The three corners' colours; a flat triangle skips the per-pixel blend, so
// meshes without vertex colours draw exactly as before vertex colours existed.
struct CornerColours {
  Rgb c[3];
  bool flat;
};

uint8_t blend_channel(double w0, double w1, double w2, uint8_t a, uint8_t b, uint8_t c) {
  return static_cast<uint8_t>(std::clamp(std::lround(w0 * a + w1 * b + w2 * c), 0L, 255L));
}

// w0..w2 are the normalised barycentric weights of the pixel centre.
Rgb colour_at(const CornerColours& k, double w0, double w1, double w2) {
  if (k.flat) return k.c[0];
  return {blend_channel(w0, w1, w2, k.c[0].r, k.c[1].r, k.c[2].r),
          blend_channel(w0, w1, w2, k.c[0].g, k.c[1].g, k.c[2].g),
          blend_channel(w0, w1, w2, k.c[0].b, k.c[1].b, k.c[2].b)};
}

// Edge-function fill, sampled at pixel centres, with a depth test. Works for
// either winding: facing is decided in 3-D by the caller, not here.
void fill_triangle(Canvas& canvas, const Rect& clip, const ScreenPoint& p0, const ScreenPoint& p1,
                   const ScreenPoint& p2, const CornerColours& colours) {
  const double area = edge(p0, p1, p2.x, p2.y);
  if (!(std::fabs(area) > 1e-12)) return;  // seen edge-on: covers no pixel centre
  const double sign = area > 0 ? 1.0 : -1.0;
  const double inverse_area = 1.0 / (sign * area);
  const PixelRange xs =
      centres_within(std::min({p0.x, p1.x, p2.x}), std::max({p0.x, p1.x, p2.x}), clip.x0, clip.x1);
  const PixelRange ys =
      centres_within(std::min({p0.y, p1.y, p2.y}), std::max({p0.y, p1.y, p2.y}), clip.y0, clip.y1);
  for (int y = ys.first; y < ys.end; ++y) {
    const double py = y + 0.5;
    for (int x = xs.first; x < xs.end; ++x) {
      const double px = x + 0.5;
      const double w0 = sign * edge(p1, p2, px, py);
      const double w1 = sign * edge(p2, p0, px, py);
      const double w2 = sign * edge(p0, p1, px, py);
      if (w0 < 0 || w1 < 0 || w2 < 0) continue;
      // Orthographic projection: depth is affine in screen space, so plain
      // barycentric interpolation is exact.
      const double depth = (w0 * p0.depth + w1 * p1.depth + w2 * p2.depth) / (sign * area);
      const size_t i = canvas.index(x, y);
      if (depth < canvas.depth[i]) {
        canvas.depth[i] = depth;
        canvas.put(x, y,
                   colour_at(colours, w0 * inverse_area, w1 * inverse_area, w2 * inverse_area));
      }
    }
  }
}

// DDA line, 2 px wide. With depth_test, samples behind the depth buffer
// (beyond kSegmentDepthBias) are skipped; otherwise drawn on top.
constexpr double kSegmentDepthBias = 0.01;  // m: an edge lying on its own face must win

struct LineEnd {
  double x, y, depth;
};

void draw_line(Canvas& canvas, const Rect& clip, LineEnd a, LineEnd b, Rgb c, bool depth_test) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  // One sample per pixel along the longer axis; the end points were fitted
  // into the panel, so the count stays within the image size.
  const int steps =
      std::max(1, static_cast<int>(std::ceil(std::max(std::fabs(dx), std::fabs(dy)))));
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    // A 2x2 stamp centred on the sample: its pixels have centres within 1 px of it.
    const int x = static_cast<int>(std::floor(a.x + t * dx - 0.5));
    const int y = static_cast<int>(std::floor(a.y + t * dy - 0.5));
    if (!depth_test) {
      canvas.fill_block(clip, x, y, 2, c);
      continue;
    }
    const double depth = a.depth + t * (b.depth - a.depth) - kSegmentDepthBias;
    for (int py = y; py < y + 2; ++py) {
      for (int px = x; px < x + 2; ++px) {
        if (clip.contains(px, py) && depth <= canvas.depth[canvas.index(px, py)]) {
          canvas.put(px, py, c);
        }
      }
    }
  }
}

void draw_line(Canvas& canvas, const Rect& clip, double x0, double y0, double x1, double y1,
               Rgb c) {
  draw_line(canvas, clip, {x0, y0, 0}, {x1, y1, 0}, c, false);
}

CornerColours corner_colours(const RenderMesh& mesh, const uint32_t* tri, bool front,
                             double intensity) {
  static const uint8_t kBackFaceBase[3] = {kBackFace.r, kBackFace.g, kBackFace.b};
  if (!front || !mesh.vertex_rgb) {
    const Rgb flat = shade(front ? mesh.rgb : kBackFaceBase, intensity);
    return {{flat, flat, flat}, true};
  }
  CornerColours k{};
  for (int corner = 0; corner < 3; ++corner) {
    k.c[corner] = shade(mesh.vertex_rgb + 3 * size_t{tri[corner]}, intensity);
  }
  k.flat = false;
  return k;
}

void draw_mesh(Canvas& canvas, const Panel& panel, const RenderMesh& mesh) {
  for (size_t t = 0; t < mesh.triangle_count; ++t) {
    const uint32_t* tri = mesh.triangles + 3 * t;
    const Vec3 a = load(mesh.positions + 3 * size_t{tri[0]});
    const Vec3 b = load(mesh.positions + 3 * size_t{tri[1]});
    const Vec3 c = load(mesh.positions + 3 * size_t{tri[2]});
    const Vec3 n = normalized(cross(b - a, c - a));  // outward for counter-clockwise winding
    if (dot(n, n) == 0) continue;                    // degenerate triangle
    // Facing in 3-D (not screen winding) so the test does not depend on the
    // image's downward y axis.
    const bool front = mesh.two_sided || dot(n, panel.forward) < 0;
    const Vec3 lit_normal = dot(n, panel.forward) < 0 ? n : -n;
    const double intensity =
        kAmbient + (1 - kAmbient) * std::max(0.0, dot(lit_normal, panel.light));
    fill_triangle(canvas, panel.rect, panel.project(a), panel.project(b), panel.project(c),
                  corner_colours(mesh, tri, front, intensity));
  }
}

void draw_segment(Canvas& canvas, const Panel& panel, const RenderSegment& s, bool depth_test) {
  const ScreenPoint a = panel.project(load(s.a));
  const ScreenPoint b = panel.project(load(s.b));
  draw_line(canvas, panel.rect, {a.x, a.y, a.depth}, {b.x, b.y, b.depth},
            {s.rgb[0], s.rgb[1], s.rgb[2]}, depth_test);
}

void draw_floor(Canvas& canvas, const Panel& panel) {
  const double y = panel.project({0, 0, 0}).y;
  draw_line(canvas, panel.rect, panel.rect.x0, y, panel.rect.x1, y, kFloor);
}

// ---------------------------------------------------------------------------
// 5x7 bitmap font for titles: one byte per row, bit 4 = leftmost column.

struct Glyph {
  char c;
  uint8_t rows[7];
};

// clang-format off
constexpr Glyph kFont[] = {
    {'A', {0b01110, 0b10001, 0b10001, 0b11111, 0b10001, 0b10001, 0b10001}},
    {'B', {0b11110, 0b10001, 0b10001, 0b11110, 0b10001, 0b10001, 0b11110}},
    {'C', {0b01110, 0b10001, 0b10000, 0b10000, 0b10000, 0b10001, 0b01110}},
    {'D', {0b11100, 0b10010, 0b10001, 0b10001, 0b10001, 0b10010, 0b11100}},
    {'E', {0b11111, 0b10000, 0b10000, 0b11110, 0b10000, 0b10000, 0b11111}},
    {'F', {0b11111, 0b10000, 0b10000, 0b11110, 0b10000, 0b10000, 0b10000}},
    {'G', {0b01110, 0b10001, 0b10000, 0b10111, 0b10001, 0b10001, 0b01111}},
    {'H', {0b10001, 0b10001, 0b10001, 0b11111, 0b10001, 0b10001, 0b10001}},
    {'I', {0b01110, 0b00100, 0b00100, 0b00100, 0b00100, 0b00100, 0b01110}},
    {'J', {0b00111, 0b00010, 0b00010, 0b00010, 0b00010, 0b10010, 0b01100}},
    {'K', {0b10001, 0b10010, 0b10100, 0b11000, 0b10100, 0b10010, 0b10001}},
    {'L', {0b10000, 0b10000, 0b10000, 0b10000, 0b10000, 0b10000, 0b11111}},
    {'M', {0b10001, 0b11011, 0b10101, 0b10101, 0b10001, 0b10001, 0b10001}},
    {'N', {0b10001, 0b10001, 0b11001, 0b10101, 0b10011, 0b10001, 0b10001}},
    {'O', {0b01110, 0b10001, 0b10001, 0b10001, 0b10001, 0b10001, 0b01110}},
    {'P', {0b11110, 0b10001, 0b10001, 0b11110, 0b10000, 0b10000, 0b10000}},
    {'Q', {0b01110, 0b10001, 0b10001, 0b10001, 0b10101, 0b10010, 0b01101}},
    {'R', {0b11110, 0b10001, 0b10001, 0b11110, 0b10100, 0b10010, 0b10001}},
    {'S', {0b01111, 0b10000, 0b10000, 0b01110, 0b00001, 0b00001, 0b11110}},
    {'T', {0b11111, 0b00100, 0b00100, 0b00100, 0b00100, 0b00100, 0b00100}},
    {'U', {0b10001, 0b10001, 0b10001, 0b10001, 0b10001, 0b10001, 0b01110}},
    {'V', {0b10001, 0b10001, 0b10001, 0b10001, 0b10001, 0b01010, 0b00100}},
    {'W', {0b10001, 0b10001, 0b10001, 0b10101, 0b10101, 0b10101, 0b01010}},
    {'X', {0b10001, 0b10001, 0b01010, 0b00100, 0b01010, 0b10001, 0b10001}},
    {'Y', {0b10001, 0b10001, 0b10001, 0b01010, 0b00100, 0b00100, 0b00100}},
    {'Z', {0b11111, 0b00001, 0b00010, 0b00100, 0b01000, 0b10000, 0b11111}},
    {'0', {0b01110, 0b10001, 0b10011, 0b10101, 0b11001, 0b10001, 0b01110}},
    {'1', {0b00100, 0b01100, 0b00100, 0b00100, 0b00100, 0b00100, 0b01110}},
    {'2', {0b01110, 0b10001, 0b00001, 0b00010, 0b00100, 0b01000, 0b11111}},
    {'3', {0b11111, 0b00010, 0b00100, 0b00010, 0b00001, 0b10001, 0b01110}},
    {'4', {0b00010, 0b00110, 0b01010, 0b10010, 0b11111, 0b00010, 0b00010}},
    {'5', {0b11111, 0b10000, 0b11110, 0b00001, 0b00001, 0b10001, 0b01110}},
    {'6', {0b00110, 0b01000, 0b10000, 0b11110, 0b10001, 0b10001, 0b01110}},
    {'7', {0b11111, 0b00001, 0b00010, 0b00100, 0b01000, 0b01000, 0b01000}},
    {'8', {0b01110, 0b10001, 0b10001, 0b01110, 0b10001, 0b10001, 0b01110}},
    {'9', {0b01110, 0b10001, 0b10001, 0b01111, 0b00001, 0b00010, 0b01100}},
    {'_', {0b00000, 0b00000, 0b00000, 0b00000, 0b00000, 0b00000, 0b11111}},
    {'-', {0b00000, 0b00000, 0b00000, 0b11111, 0b00000, 0b00000, 0b00000}},
    {'.', {0b00000, 0b00000, 0b00000, 0b00000, 0b00000, 0b01100, 0b01100}},
};
// clang-format on

// nullptr for space and for characters the font lacks (drawn as blanks).
const Glyph* find_glyph(char c) {
  if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  for (const Glyph& g : kFont)
    if (g.c == c) return &g;
  return nullptr;
}

constexpr int kTextPad = 4;  // pixels around the title

int glyph_scale(int image_height) { return image_height >= 200 ? 2 : 1; }

// Height of the band reserved above the drawing; 0 without a title.
int title_band(const RenderOptions& options) {
  if (!options.title || !*options.title) return 0;
  return 7 * glyph_scale(options.height) + 2 * kTextPad;
}

void draw_title(Canvas& canvas, const char* title) {
  const int s = glyph_scale(canvas.height);
  const Rect clip{0, 0, canvas.width, canvas.height};
  int x = kTextPad;
  for (const char* p = title; *p && x < canvas.width; ++p, x += 6 * s) {
    const Glyph* g = find_glyph(*p);
    if (!g) continue;
    for (int row = 0; row < 7; ++row)
      for (int col = 0; col < 5; ++col)
        if (g->rows[row] & (0x10 >> col))
          canvas.fill_block(clip, x + col * s, kTextPad + row * s, s, kText);
  }
}

// ---------------------------------------------------------------------------
// Input checking and layout.

constexpr int kMaxDimension = 8192;

// Checks pointers, indices and coordinates, and gathers the bounds of everything
// to fit. Returns an empty string when the input is usable.
std::string check_input(const std::vector<RenderMesh>& meshes,
                        const std::vector<RenderSegment>& segments, const RenderOptions& options,
                        Bounds& bounds) {
  if (options.panel_width < 1 || options.panel_width > kMaxDimension || options.height < 1 ||
      options.height > kMaxDimension) {
    return "panel_width and height must be in 1.." + std::to_string(kMaxDimension);
  }
  bool drawable = !segments.empty();
  for (size_t m = 0; m < meshes.size(); ++m) {
    const RenderMesh& mesh = meshes[m];
    const std::string name = "mesh " + std::to_string(m);
    if (mesh.vertex_count > 0 && !mesh.positions) return name + ": positions is null";
    if (mesh.triangle_count > 0 && !mesh.triangles) return name + ": triangles is null";
    for (size_t v = 0; v < mesh.vertex_count; ++v) {
      const double* p = mesh.positions + 3 * v;
      if (!finite3(p)) return name + ": vertex " + std::to_string(v) + " is not finite";
      bounds.add(load(p));
    }
    for (size_t i = 0; i < 3 * mesh.triangle_count; ++i) {
      if (mesh.triangles[i] >= mesh.vertex_count) {
        return name + ": triangle " + std::to_string(i / 3) + " has index " +
               std::to_string(mesh.triangles[i]) + " >= vertex_count " +
               std::to_string(mesh.vertex_count);
      }
    }
    drawable = drawable || mesh.triangle_count > 0;
  }
  for (size_t s = 0; s < segments.size(); ++s) {
    if (!finite3(segments[s].a) || !finite3(segments[s].b)) {
      return "segment " + std::to_string(s) + " is not finite";
    }
    bounds.add(load(segments[s].a));
    bounds.add(load(segments[s].b));
  }
  if (!drawable) return "nothing to draw (no triangles and no segments)";
  return std::string();
}

// Both panels share one scale and one vertical placement, so heights can be
// compared across them; each is centred horizontally on its own extent.
std::string layout_panels(const Bounds& bounds, const RenderOptions& options, Panel& front,
                          Panel& side) {
  const int w = options.panel_width, h = options.height;
  const int band = title_band(options);
  const int margin = std::max(4, static_cast<int>(std::lround(0.06 * std::min(w, h))));
  const double avail_w = w - 2.0 * margin, avail_h = h - 2.0 * margin - band;
  if (avail_w < 1 || avail_h < 1) return "image too small for the margins and title";

  const Vec3 size = bounds.size(), centre = bounds.centre();
  const double horizontal = std::max(size.x, size.y);  // side shows x, front shows y
  constexpr double kTiny = 1e-12;
  double scale = std::numeric_limits<double>::infinity();
  if (horizontal > kTiny) scale = std::min(scale, avail_w / horizontal);
  if (size.z > kTiny) scale = std::min(scale, avail_h / size.z);
  if (!std::isfinite(scale)) scale = 1;  // a single point: any scale will do

  front.right = {0, -1, 0};
  front.forward = {1, 0, 0};
  side.right = {1, 0, 0};
  side.forward = {0, 1, 0};
  int x0 = 0;
  for (Panel* p : {&front, &side}) {
    p->rect = {x0, 0, x0 + w, h};
    p->scale = scale;
    p->u_centre = dot(centre, p->right);
    p->v_centre = centre.z;
    p->px_centre_x = x0 + 0.5 * w;
    p->px_centre_y = band + margin + 0.5 * avail_h;
    p->light = camera_light(p->right, p->forward);
    x0 += w;
  }
  return std::string();
}

void draw_scene(Canvas& canvas, const Panel& panel, const std::vector<RenderMesh>& meshes,
                const std::vector<RenderSegment>& segments, const RenderOptions& options) {
  if (options.draw_floor) draw_floor(canvas, panel);  // first, so meshes standing on it cover it
  for (const RenderMesh& mesh : meshes) draw_mesh(canvas, panel, mesh);
  for (const RenderSegment& segment : segments) {
    draw_segment(canvas, panel, segment, options.segments_depth_tested);
  }
}

bool render(const std::vector<RenderMesh>& meshes, const std::vector<RenderSegment>& segments,
            const RenderOptions& options, const char* where, RenderedImage* image,
            std::string* error) {
  Bounds bounds;
  std::string problem = check_input(meshes, segments, options, bounds);
  if (!problem.empty()) {
    set_error(error, where, problem);
    return false;
  }
  if (options.draw_floor) bounds.add({bounds.lo.x, bounds.lo.y, 0});  // keep the floor in view
  Panel front, side;
  problem = layout_panels(bounds, options, front, side);
  if (!problem.empty()) {
    set_error(error, where, problem);
    return false;
  }

  Canvas canvas(2 * options.panel_width, options.height);
  draw_scene(canvas, front, meshes, segments, options);
  draw_scene(canvas, side, meshes, segments, options);
  for (int y = 0; y < canvas.height; ++y) canvas.put(options.panel_width, y, kDivider);
  if (title_band(options) > 0) draw_title(canvas, options.title);
  image->width = canvas.width;
  image->height = canvas.height;
  image->rgb = std::move(canvas.rgb);
  return true;
}

}  // namespace

bool render_png(const std::string& path, const std::vector<RenderMesh>& meshes,
                const std::vector<RenderSegment>& segments, const RenderOptions& options,
                std::string* error) {
  try {
    RenderedImage image;
    if (!render(meshes, segments, options, "render_png", &image, error)) return false;
    return write_png_rgb(path, image.width, image.height, image.rgb, error);
  } catch (const std::exception& e) {  // in practice std::bad_alloc for huge images
    set_error(error, "render_png", e.what());
  } catch (...) {
    set_error(error, "render_png", "unknown exception");
  }
  return false;
}

bool render_image(const std::vector<RenderMesh>& meshes, const std::vector<RenderSegment>& segments,
                  const RenderOptions& options, RenderedImage* image, std::string* error) {
  try {
    return render(meshes, segments, options, "render_image", image, error);
  } catch (const std::exception& e) {
    set_error(error, "render_image", e.what());
  } catch (...) {
    set_error(error, "render_image", "unknown exception");
  }
  return false;
}

bool write_png_rgb(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb,
                   std::string* error) {
  constexpr const char* kWhere = "write_png_rgb";
  if (width < 1 || height < 1) {
    set_error(error, kWhere, "width and height must be positive");
    return false;
  }
  // size_t is at least 64 bits on the targets, so int * int * 3 cannot overflow.
  if (rgb.size() != static_cast<size_t>(width) * static_cast<size_t>(height) * 3) {
    set_error(error, kWhere, "rgb must hold width * height * 3 bytes");
    return false;
  }
  try {
    return write_file(path, encode_png(width, height, rgb), kWhere, error);
  } catch (const std::exception& e) {
    set_error(error, kWhere, e.what());
  } catch (...) {
    set_error(error, kWhere, "unknown exception");
  }
  return false;
}

}  // namespace seat_app
