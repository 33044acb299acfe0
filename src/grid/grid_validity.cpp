// The grid's validity (docs/metrics.md, "Validity").
#include "grid/grid_validity.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "geometry/box_tree.h"
#include "geometry/surface_intersections.h"
#include "geometry/triangle_geometry.h"
#include "grid/extra_faces.h"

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

// Convex when every turn (e_i x e_i+1) . n is positive, n the best-fit
// normal. The turns are the same whether or not the quad is first projected
// onto the plane (the off-plane parts drop out of the triple product), so no
// projection is needed. A turn within 1e-12 of its edges' product counts as
// straight: rounding must not decide whether a quad with three collinear
// corners is convex.
bool is_convex_quad(const std::array<Eigen::Vector3d, 4>& q) {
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

bool share_vertex(const std::array<uint32_t, 4>& a, const std::array<uint32_t, 4>& b) {
  for (uint32_t x : a)
    for (uint32_t y : b)
      if (x == y) return true;
  return false;
}

bool faces_intersect(const std::vector<Eigen::Vector3d>& v, const std::array<uint32_t, 4>& a,
                     const std::array<uint32_t, 4>& b, double tolerance) {
  // The same two triangles per quad as the surface queries use.
  const std::array<std::array<uint32_t, 3>, 2> ta = {{{a[0], a[1], a[2]}, {a[0], a[2], a[3]}}};
  const std::array<std::array<uint32_t, 3>, 2> tb = {{{b[0], b[1], b[2]}, {b[0], b[2], b[3]}}};
  for (const auto& x : ta)
    for (const auto& y : tb)
      if (triangles_intersect(v[x[0]], v[x[1]], v[x[2]], v[y[0]], v[y[1]], v[y[2]], tolerance))
        return true;
  return false;
}

void count_self_intersections(const QuadMesh& mesh, GridValidity& out) {
  const std::vector<std::array<uint32_t, 4>>& quads = mesh.quads;
  const uint32_t faces = static_cast<uint32_t>(quads.size());
  std::vector<Box3> boxes(faces);
  Box3 all;
  for (uint32_t f = 0; f < faces; ++f) {
    for (uint32_t k : quads[f]) boxes[f].extend(mesh.vertices[k]);
    all.extend(boxes[f]);
  }
  if (faces == 0) return;
  // Plane distances below 1e-9 of the seat's size are rounding: a flat
  // seat's faces then meet only where they really overlap.
  const double tolerance = 1e-9 * (all.hi - all.lo).norm();
  std::vector<uint8_t> involved(faces, 0);
  for_each_overlapping_pair(boxes, [&](uint32_t a, uint32_t b) {
    if (share_vertex(quads[a], quads[b])) return;
    if (involved[a] && involved[b]) return;  // nothing left to learn
    if (faces_intersect(mesh.vertices, quads[a], quads[b], tolerance))
      involved[a] = involved[b] = 1;
  });
  for (uint8_t x : involved) out.self_intersecting_faces += x;
}

void count_non_convex(const QuadMesh& mesh, GridValidity& out) {
  for (const std::array<uint32_t, 4>& qi : mesh.quads) {
    const std::array<Eigen::Vector3d, 4> q = {mesh.vertices[qi[0]], mesh.vertices[qi[1]],
                                              mesh.vertices[qi[2]], mesh.vertices[qi[3]]};
    out.non_convex_faces += is_convex_quad(q) ? 0 : 1;
  }
}

void set_bits(GridValidity& out) {
  if (out.self_intersecting_faces > 0) out.validity |= SEAT_INVALID_SELF_INTERSECTION;
  if (out.non_convex_faces > 0) out.validity |= SEAT_INVALID_NON_CONVEX;
  if (out.short_edges > 0) out.validity |= SEAT_INVALID_SHORT_EDGE;
}

}  // namespace

bool quad_is_convex(const std::array<Eigen::Vector3d, 4>& q) { return is_convex_quad(q); }

GridValidity check_grid_validity(const SeatGrid& grid, double min_edge_length) {
  GridValidity out;
  const QuadMesh mesh = quad_mesh(grid);
  count_short_edges(grid, mesh, min_edge_length, out);
  count_non_convex(mesh, out);
  count_self_intersections(mesh, out);
  set_bits(out);
  return out;
}

GridValidity check_surface_validity(const SeatGrid& surface, double min_edge_length) {
  GridValidity out;
  SeatGrid sheet = surface;
  sheet.detached.clear();
  const QuadMesh mesh = quad_mesh(sheet);
  count_short_edges(sheet, mesh, min_edge_length, out);
  count_non_convex(mesh, out);
  Box3 all;
  for (const Eigen::Vector3d& v : mesh.vertices) all.extend(v);
  const double tolerance = mesh.vertices.empty() ? 0.0 : 1e-9 * (all.hi - all.lo).norm();
  const SurfaceIntersections hits =
      find_surface_intersections(mesh.vertices, mesh.quads, tolerance);
  out.self_intersecting_faces = static_cast<uint32_t>(hits.quads.size());
  out.broken_faces = hits.quads;
  for (uint32_t f = 0; f < mesh.quads.size(); ++f) {
    const std::array<uint32_t, 4>& q = mesh.quads[f];
    bool bad = !is_convex_quad(
        {mesh.vertices[q[0]], mesh.vertices[q[1]], mesh.vertices[q[2]], mesh.vertices[q[3]]});
    for (int k = 0; k < 4; ++k)
      bad = bad || (mesh.vertices[q[k]] - mesh.vertices[q[(k + 1) % 4]]).norm() < min_edge_length;
    if (bad) out.broken_faces.push_back(f);
  }
  std::sort(out.broken_faces.begin(), out.broken_faces.end());
  out.broken_faces.erase(std::unique(out.broken_faces.begin(), out.broken_faces.end()),
                         out.broken_faces.end());
  set_bits(out);
  return out;
}

}  // namespace seat
