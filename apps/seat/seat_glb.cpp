#include "seat_glb.h"

#include <algorithm>
#include <set>
#include <utility>

#include "colour_scale.h"
#include "glb_writer.h"
#include "seat_surface.h"

namespace seat_app {
namespace {

std::vector<uint8_t> colours(const std::vector<double>& pressure, const uint8_t neutral[3]) {
  std::vector<uint8_t> rgb(3 * pressure.size());
  for (size_t v = 0; v < pressure.size(); ++v) pressure_rgb(pressure[v], neutral, &rgb[3 * v]);
  return rgb;
}

GlbMesh seat_mesh(const SeatRun& run, const BodyFrame& frame) {
  SurfaceMesh s = seat_surface(run, frame);
  GlbMesh m;
  m.name = "seat";
  m.rgb = colours(s.pressure_pa, kSeatNeutral);
  m.positions = std::move(s.positions);
  m.normals = std::move(s.normals);
  m.scalar = std::move(s.pressure_pa);
  m.indices = std::move(s.triangles);
  m.double_sided = true;  // a sheet: seen from below too
  m.extras = {{"role", "seat_surface"},
              {"colour", "contact pressure of the elastic bed (colour_scale)"},
              {"_PRESSURE", "the contact pressure at each vertex, Pa"}};
  return m;
}

// The quads' edges as lines, each once; the quads themselves in the extras,
// indices into this mesh's vertices, for tools that rebuild the mesh.
GlbMesh control_lines(const SeatRun& run, const BodyFrame& frame) {
  const ControlMesh c = control_mesh(run, frame);
  std::set<std::pair<uint32_t, uint32_t>> edges;
  for (size_t q = 0; q + 3 < c.quads.size(); q += 4)
    for (int k = 0; k < 4; ++k) edges.insert(std::minmax(c.quads[q + k], c.quads[q + (k + 1) % 4]));
  GlbMesh m;
  m.name = "control mesh";
  m.positions = c.positions;
  for (const auto& e : edges) m.indices.insert(m.indices.end(), {e.first, e.second});
  m.lines = true;
  m.base_rgb[0] = m.base_rgb[1] = m.base_rgb[2] = 40;
  m.extras = {{"role", "control_mesh"},
              {"quads", c.quads},
              {"face_kinds", c.kinds},
              {"description",
               "the seat's quads (4 indices into this mesh's POSITION each, facing the body by "
               "the right-hand rule): the control mesh of the seat surface; face_kinds: "
               "SEAT_FACE_* (0 support, 1 connector, 2 armrest, 3 border, 4 ground)"}};
  return m;
}

GlbMesh body_mesh(const BodyArrays& body, const SeatRun& run) {
  GlbMesh m;
  m.name = "body";
  m.positions = body.positions;
  m.normals = body.normals;
  m.rgb = colours(run.importance, kBodyNeutral);
  m.indices = body.triangles;
  m.extras = {
      {"role", "body"},
      {"colour", "importance map: the support pressure of a conforming seat (colour_scale)"}};
  return m;
}

}  // namespace

bool write_seat_glb(const std::string& path, const BodyArrays& body, const SeatRun& run,
                    const BodyFrame& frame, const nlohmann::json& report, std::string* error) {
  nlohmann::json seat = report;
  seat["colour_scale"] = colour_scale_json();
  seat["frame"] = "glTF's: metres, +Y up, the person facing +Z, the person's left at +X";
  const std::vector<GlbMesh> meshes = {seat_mesh(run, frame), control_lines(run, frame),
                                       body_mesh(body, run)};
  return write_glb(path, meshes, {{"seat", seat}}, std::string("seat ") + seat_version_string(),
                   error);
}

}  // namespace seat_app
