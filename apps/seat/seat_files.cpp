#include "seat_files.h"

#include <algorithm>
#include <cstdio>
#include <set>
#include <utility>

#include "atomic_file.h"
#include "colour_scale.h"
#include "four_views.h"

namespace seat_app {
namespace {

// One colour a face kind, the same in the MTL and the picture.
struct KindColour {
  int32_t kind;
  uint8_t rgb[3];
};
constexpr KindColour kKindColours[] = {{SEAT_FACE_SUPPORT, {70, 130, 180}},
                                       {SEAT_FACE_CONNECTOR, {140, 180, 215}},
                                       {SEAT_FACE_ARMREST, {230, 140, 50}},
                                       {SEAT_FACE_BORDER, {150, 150, 150}},
                                       {SEAT_FACE_GROUND, {90, 90, 90}}};
constexpr uint8_t kUnknownKind[3] = {230, 0, 230};
constexpr uint8_t kEdge[3] = {30, 30, 30};

std::string without_extension(const std::string& path) {
  const size_t slash = path.find_last_of('/'), dot = path.find_last_of('.');
  return dot != std::string::npos && (slash == std::string::npos || dot > slash)
             ? path.substr(0, dot)
             : path;
}

std::string file_name(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

bool write_mtl(const std::string& path, std::string* error) {
  AtomicFile f(path);
  if (!f.ok()) {
    *error = f.open_error();
    return false;
  }
  std::fprintf(f.get(), "# seat generate: one material a face kind\n");
  for (const KindColour& k : kKindColours) {
    std::fprintf(f.get(), "newmtl %s\nKd %.3f %.3f %.3f\n", face_kind_name(k.kind),
                 k.rgb[0] / 255.0, k.rgb[1] / 255.0, k.rgb[2] / 255.0);
  }
  return f.commit(error);
}

void write_obj_faces(FILE* f, const SeatRun& seat) {
  int32_t current = -2;  // no group yet
  for (size_t q = 0; q < seat.faces.size(); ++q) {
    const int32_t kind = seat.faces[q].kind;
    if (kind != current) {
      std::fprintf(f, "g %s\nusemtl %s\n", face_kind_name(kind), face_kind_name(kind));
      current = kind;
    }
    const uint32_t* v = &seat.quads[4 * q];
    std::fprintf(f, "f %u %u %u %u\n", v[0] + 1, v[1] + 1, v[2] + 1, v[3] + 1);
  }
}

// Two triangles a quad (0-1-2, 0-2-3), one mesh a face kind.
std::vector<std::vector<uint32_t>> triangles_by_kind(const SeatRun& seat) {
  std::vector<std::vector<uint32_t>> out(std::size(kKindColours) + 1);
  for (size_t q = 0; q < seat.faces.size(); ++q) {
    size_t slot = std::size(kKindColours);
    for (size_t k = 0; k < std::size(kKindColours); ++k)
      if (kKindColours[k].kind == seat.faces[q].kind) slot = k;
    const uint32_t* v = &seat.quads[4 * q];
    out[slot].insert(out[slot].end(), {v[0], v[1], v[2], v[0], v[2], v[3]});
  }
  return out;
}

// Each quad edge once.
std::vector<RenderSegment> quad_edges(const std::vector<double>& vertices, const SeatRun& seat) {
  std::set<std::pair<uint32_t, uint32_t>> seen;
  std::vector<RenderSegment> out;
  for (size_t q = 0; q < seat.faces.size(); ++q) {
    for (int e = 0; e < 4; ++e) {
      const uint32_t a = seat.quads[4 * q + e], b = seat.quads[4 * q + (e + 1) % 4];
      if (!seen.insert(std::minmax(a, b)).second) continue;
      RenderSegment s{};
      std::copy(&vertices[3 * a], &vertices[3 * a] + 3, s.a);
      std::copy(&vertices[3 * b], &vertices[3 * b] + 3, s.b);
      std::copy(kEdge, kEdge + 3, s.rgb);
      out.push_back(s);
    }
  }
  return out;
}

}  // namespace

bool write_seat_obj(const std::string& path, const std::string& body_name, const SeatRun& seat,
                    std::string* error) {
  // A device or a pipe has no folder beside it: its OBJ names no material
  // file (the face groups still carry the kinds' names).
  const bool stream = is_stream_destination(path);
  const std::string mtl = without_extension(path) + ".mtl";
  if (!stream && !write_mtl(mtl, error)) return false;
  AtomicFile file(path);
  if (!file.ok()) {
    *error = file.open_error();
    return false;
  }
  FILE* f = file.get();
  std::fprintf(f,
               "# seat generate: the seat of %s, written by seat %s\n"
               "# %u x %u quads (rows from the feet to the upper back, columns from the person's\n"
               "# left to right), row-major; each quad's normal faces the body. The body's units\n"
               "# and axes. Face kinds: support, connector, armrest, border, ground.\n"
               "# Then %u faces outside the grid (the initial model's armrests and connectors).\n",
               body_name.c_str(), seat_version_string(), seat.rows, seat.cols, seat.extra_faces);
  if (!stream) std::fprintf(f, "mtllib %s\n", file_name(mtl).c_str());
  std::fprintf(f, "o seat\n");
  for (size_t i = 0; i + 2 < seat.vertices.size(); i += 3) {
    std::fprintf(f, "v %.6f %.6f %.6f\n", seat.vertices[i], seat.vertices[i + 1],
                 seat.vertices[i + 2]);
  }
  write_obj_faces(f, seat);
  return file.commit(error);
}

bool write_seat_picture(const std::string& path, const std::string& title,
                        const std::vector<double>& seat_vertices, const SeatRun& seat,
                        const BodyArrays& body, bool plain_body, std::string* error) {
  // The body by the one pressure scale of the glTF and the viewer.
  std::vector<uint8_t> body_rgb;
  if (!plain_body && !seat.importance.empty()) {
    body_rgb.resize(3 * seat.importance.size());
    for (size_t v = 0; v < seat.importance.size(); ++v)
      pressure_rgb(seat.importance[v], kBodyNeutral, &body_rgb[3 * v]);
  }
  RenderMesh body_mesh;
  body_mesh.positions = body.positions.data();
  body_mesh.vertex_count = body.positions.size() / 3;
  body_mesh.triangles = body.triangles.data();
  body_mesh.triangle_count = body.triangles.size() / 3;
  std::copy(kBodyNeutral, kBodyNeutral + 3, body_mesh.rgb);
  if (!plain_body && body_rgb.size() == body.positions.size())
    body_mesh.vertex_rgb = body_rgb.data();
  std::vector<RenderMesh> meshes = {body_mesh};
  const std::vector<std::vector<uint32_t>> triangles = triangles_by_kind(seat);
  // The seat by the elastic bed's contact pressure on the same scale, each
  // kind's own colour where nothing presses.
  const size_t seat_count = seat_vertices.size() / 3;
  const bool pressed = seat.seat_pressure.size() == seat_count;
  std::vector<std::vector<uint8_t>> seat_rgb(triangles.size());
  for (size_t k = 0; k < triangles.size(); ++k) {
    if (triangles[k].empty()) continue;
    const uint8_t* neutral = k < std::size(kKindColours) ? kKindColours[k].rgb : kUnknownKind;
    if (pressed) {
      seat_rgb[k].resize(3 * seat_count);
      for (size_t v = 0; v < seat_count; ++v)
        pressure_rgb(seat.seat_pressure[v], neutral, &seat_rgb[k][3 * v]);
    }
    RenderMesh m;
    if (pressed) m.vertex_rgb = seat_rgb[k].data();
    m.positions = seat_vertices.data();
    m.vertex_count = seat_vertices.size() / 3;
    m.triangles = triangles[k].data();
    m.triangle_count = triangles[k].size() / 3;
    const uint8_t* rgb = k < std::size(kKindColours) ? kKindColours[k].rgb : kUnknownKind;
    std::copy(rgb, rgb + 3, m.rgb);
    m.two_sided = true;
    meshes.push_back(m);
  }
  RenderOptions options;
  options.panel_width = 360;
  options.height = 400;
  options.segments_depth_tested = true;
  return write_four_view_png(path, title, meshes, quad_edges(seat_vertices, seat), options, error);
}

}  // namespace seat_app
