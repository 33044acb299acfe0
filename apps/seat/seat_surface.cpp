#include "seat_surface.h"

#include <cmath>

namespace seat_app {

ControlMesh control_mesh(const SeatRun& run, const BodyFrame& frame) {
  ControlMesh c;
  c.positions = run.vertices;
  points_to_seat_frame(frame, c.positions);
  c.quads = run.quads;
  for (const seat_face_t& f : run.faces) c.kinds.push_back(f.kind);
  return c;
}

namespace {

// The quad grid drawn flat: what the surface is when the weighted fitting is
// off or fell back to the control mesh's own quads; each quad has its four
// corners of its own and the quad's normal (its diagonals' cross product).
SurfaceMesh flat_quads(const SeatRun& run, const BodyFrame& frame) {
  const ControlMesh c = control_mesh(run, frame);
  SurfaceMesh s;
  for (size_t q = 0; q + 3 < c.quads.size(); q += 4) {
    const double* v[4];
    for (int k = 0; k < 4; ++k) v[k] = &c.positions[3 * c.quads[q + k]];
    const double d0[3] = {v[2][0] - v[0][0], v[2][1] - v[0][1], v[2][2] - v[0][2]};
    const double d1[3] = {v[3][0] - v[1][0], v[3][1] - v[1][1], v[3][2] - v[1][2]};
    double n[3] = {d0[1] * d1[2] - d0[2] * d1[1], d0[2] * d1[0] - d0[0] * d1[2],
                   d0[0] * d1[1] - d0[1] * d1[0]};
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double& x : n) x = length > 0 ? x / length : 0.0;
    if (!(length > 0)) n[2] = 1;  // a collapsed quad: any unit normal
    const uint32_t first = static_cast<uint32_t>(s.positions.size() / 3);
    for (int k = 0; k < 4; ++k) {
      s.positions.insert(s.positions.end(), v[k], v[k] + 3);
      s.normals.insert(s.normals.end(), n, n + 3);
      const uint32_t vertex = c.quads[q + k];
      s.pressure_pa.push_back(vertex < run.seat_pressure.size() ? run.seat_pressure[vertex] : 0.0);
    }
    s.triangles.insert(s.triangles.end(),
                       {first, first + 1, first + 2, first, first + 2, first + 3});
  }
  return s;
}

// The smooth surface: vertices shared, the limit normals, each quad split
// as the library's metrics split it (v0 v1 v2, v0 v2 v3).
SurfaceMesh smooth_surface(const SeatRun& run, const BodyFrame& frame) {
  SurfaceMesh s;
  s.positions = run.surface_vertices;
  points_to_seat_frame(frame, s.positions);
  s.normals = run.surface_normals;
  points_to_seat_frame(frame, s.normals);  // a rotation and a positive scale
  for (size_t i = 0; i + 2 < s.normals.size(); i += 3) {
    const double length =
        std::sqrt(s.normals[i] * s.normals[i] + s.normals[i + 1] * s.normals[i + 1] +
                  s.normals[i + 2] * s.normals[i + 2]);
    for (int k = 0; k < 3; ++k) s.normals[i + k] = length > 0 ? s.normals[i + k] / length : 0.0;
  }
  s.pressure_pa = run.surface_pressure;
  s.pressure_pa.resize(s.positions.size() / 3, 0.0);
  const std::vector<uint32_t>& q = run.surface_quads;
  for (size_t i = 0; i + 3 < q.size(); i += 4)
    s.triangles.insert(s.triangles.end(), {q[i], q[i + 1], q[i + 2], q[i], q[i + 2], q[i + 3]});
  return s;
}

}  // namespace

SurfaceMesh seat_surface(const SeatRun& run, const BodyFrame& frame) {
  const bool smooth = run.metrics.surface_status == SEAT_SURFACE_FITTED ||
                      run.metrics.surface_status == SEAT_SURFACE_REFITTED ||
                      run.metrics.surface_status == SEAT_SURFACE_LIMIT;
  return smooth && !run.surface_quads.empty() ? smooth_surface(run, frame) : flat_quads(run, frame);
}

}  // namespace seat_app
