// The grid's validity (docs/metrics.md, "Validity").
#include "grid/grid_validity.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "grid/extra_faces.h"
#include "grid/triangulated_validity.h"

namespace seat {
namespace {

// The grid's vertices, then those of the faces outside it, which number on
// from them (seat.h), and every quad: the grid's, then theirs.
struct QuadMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<uint32_t, 4>> quads;
  size_t grid_vertices = 0;
};

QuadMesh quad_mesh(const SeatGrid& grid) {
  QuadMesh m;
  m.vertices = grid.vertices;
  m.grid_vertices = grid.vertices.size();
  for (uint32_t r = 0; r < grid.rows; ++r)
    for (uint32_t c = 0; c < grid.cols; ++c) m.quads.push_back(grid.quad(r, c));
  const ExtraFaces extra = extra_faces(grid);
  m.vertices.insert(m.vertices.end(), extra.vertices.begin(), extra.vertices.end());
  m.quads.insert(m.quads.end(), extra.quads.begin(), extra.quads.end());
  return m;
}

void count_short_edges(const SeatGrid& grid, const QuadMesh& mesh, double limit,
                       GridValidity& out) {
  double shortest = std::numeric_limits<double>::infinity();
  auto edge = [&](uint32_t a, uint32_t b) {
    const double length = (mesh.vertices[a] - mesh.vertices[b]).norm();
    shortest = std::min(shortest, length);
    if (length < limit) ++out.short_edges;
  };
  // Grid lines only: the diagonals are the metrics' triangulation, not edges
  // of the seat.
  for (uint32_t r = 0; r <= grid.rows; ++r)
    for (uint32_t c = 0; c < grid.cols; ++c)
      edge(grid.vertex_index(r, c), grid.vertex_index(r, c + 1));
  for (uint32_t r = 0; r < grid.rows; ++r)
    for (uint32_t c = 0; c <= grid.cols; ++c)
      edge(grid.vertex_index(r, c), grid.vertex_index(r + 1, c));
  // The faces outside the grid: each of their edges once (the connector and
  // its armrest share one), the grid's own skipped.
  std::vector<std::pair<uint32_t, uint32_t>> extra;
  for (size_t f = size_t{grid.rows} * grid.cols; f < mesh.quads.size(); ++f) {
    for (int k = 0; k < 4; ++k) {
      const uint32_t a = mesh.quads[f][k], b = mesh.quads[f][(k + 1) % 4];
      if (std::max(a, b) >= mesh.grid_vertices) extra.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(extra.begin(), extra.end());
  extra.erase(std::unique(extra.begin(), extra.end()), extra.end());
  for (const auto& e : extra) edge(e.first, e.second);
  out.min_edge_length = std::isfinite(shortest) ? shortest : 0.0;
}

}  // namespace

// Convex when every turn (e_i x e_i+1) . n is positive, n the best-fit
// normal. The turns are the same whether or not the quad is first projected
// onto the plane (the off-plane parts drop out of the triple product), so no
// projection is needed. A turn within 1e-12 of its edges' product counts as
// straight: rounding must not decide whether a quad with three collinear
// corners is convex.
bool is_convex(const std::array<Eigen::Vector3d, 4>& q) {
  const Eigen::Vector3d n = (q[2] - q[0]).cross(q[3] - q[1]);
  const double scale = (q[2] - q[0]).norm() * (q[3] - q[1]).norm();
  if (!(n.norm() > 1e-12 * scale)) return false;  // zero area
  const Eigen::Vector3d unit = n.normalized();
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d e0 = q[(i + 1) % 4] - q[i];
    const Eigen::Vector3d e1 = q[(i + 2) % 4] - q[(i + 1) % 4];
    if (!(e0.cross(e1).dot(unit) > 1e-12 * e0.norm() * e1.norm())) return false;
  }
  return true;
}

namespace {

// Worst planarity over all quads and over the supporting ones; the faces
// outside the grid support nothing they were fitted to but the armrest's
// rectangle, which is planar by construction.
void measure_planarity(const SeatGrid& grid, const QuadMesh& mesh, GridValidity& out) {
  const size_t grid_faces = size_t{grid.rows} * grid.cols;
  for (size_t f = 0; f < mesh.quads.size(); ++f) {
    const std::array<uint32_t, 4>& q = mesh.quads[f];
    const double p = quad_planarity(mesh.vertices[q[0]], mesh.vertices[q[1]], mesh.vertices[q[2]],
                                    mesh.vertices[q[3]]);
    out.max_planarity = std::max(out.max_planarity, p);
    if (f < grid_faces && grid.faces[f].kind == SEAT_FACE_SUPPORT)
      out.max_support_planarity = std::max(out.max_support_planarity, p);
  }
}

}  // namespace

namespace {

GridValidity validity_of(const SeatGrid& grid, double min_edge_length, const Progress* progress) {
  GridValidity out;
  const QuadMesh mesh = quad_mesh(grid);
  count_short_edges(grid, mesh, min_edge_length, out);
  for (const std::array<uint32_t, 4>& qi : mesh.quads) {
    const std::array<Eigen::Vector3d, 4> q = {mesh.vertices[qi[0]], mesh.vertices[qi[1]],
                                              mesh.vertices[qi[2]], mesh.vertices[qi[3]]};
    out.non_convex_faces += is_convex(q) ? 0 : 1;
  }
  const TriangulatedIntersections hits =
      find_triangulated_intersections(mesh.vertices, mesh.quads, progress);
  out.self_intersecting_faces = hits.faces;
  out.self_intersecting_triangle_pairs = hits.triangle_pairs;
  out.intersecting = hits.involved;
  measure_planarity(grid, mesh, out);
  if (out.self_intersecting_faces > 0) out.validity |= SEAT_INVALID_SELF_INTERSECTION;
  if (out.non_convex_faces > 0) out.validity |= SEAT_INVALID_NON_CONVEX;
  if (out.short_edges > 0) out.validity |= SEAT_INVALID_SHORT_EDGE;
  return out;
}

// A grid quad is at fault when it intersects another (or folds onto
// itself), is not convex, or has an edge shorter than the limit.
std::vector<uint32_t> faults(const SeatGrid& grid, const GridValidity& v, double min_edge_length) {
  std::vector<uint32_t> out;
  const size_t faces = std::min(v.intersecting.size(), size_t{grid.rows} * grid.cols);
  for (uint32_t f = 0; f < faces; ++f) {
    const std::array<uint32_t, 4> q = grid.quad(f / grid.cols, f % grid.cols);
    const std::array<Eigen::Vector3d, 4> p = {grid.vertices[q[0]], grid.vertices[q[1]],
                                              grid.vertices[q[2]], grid.vertices[q[3]]};
    bool bad = v.intersecting[f] != 0 || !is_convex(p);
    for (int k = 0; k < 4; ++k) bad = bad || (p[k] - p[(k + 1) % 4]).norm() < min_edge_length;
    if (bad) out.push_back(f);
  }
  return out;
}

}  // namespace

GridValidity check_grid_validity(const SeatGrid& grid, double min_edge_length,
                                 const Progress* progress) {
  return validity_of(grid, min_edge_length, progress);
}

GridValidity check_surface_validity(const SeatGrid& surface, double min_edge_length,
                                    const Progress* progress) {
  SeatGrid sheet = surface;
  sheet.detached.clear();
  GridValidity out = validity_of(sheet, min_edge_length, progress);
  out.broken_faces = faults(sheet, out, min_edge_length);
  return out;
}

}  // namespace seat
