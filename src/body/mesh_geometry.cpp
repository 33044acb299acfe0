// Mesh integrals by signed tetrahedra (the divergence theorem) and area-weighted normals.
#include "body/mesh_geometry.h"

#include <Eigen/Geometry>
#include <algorithm>

#include "core/checked_fill.h"
#include "core/numeric.h"

namespace seat {

bool is_degenerate(const std::vector<Eigen::Vector3d>& positions,
                   const std::array<uint32_t, 3>& t) {
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
  const Eigen::Vector3d& a = positions[t[0]];
  const Eigen::Vector3d& b = positions[t[1]];
  const Eigen::Vector3d& c = positions[t[2]];
  const double longest =
      std::max({(b - a).squaredNorm(), (c - a).squaredNorm(), (c - b).squaredNorm()});
  return (b - a).cross(c - a).norm() <= kDegenerateArea * longest;
}

double enclosed_volume(const std::vector<Eigen::Vector3d>& positions, const Triangles& triangles) {
  if (positions.empty()) return 0.0;
  const Eigen::Vector3d origin = positions.front();  // any point: the sum does not depend on it
  double six_volume = 0;
  for (const std::array<uint32_t, 3>& t : triangles) {
    const Eigen::Vector3d a = positions[t[0]] - origin;
    six_volume += a.dot((positions[t[1]] - origin).cross(positions[t[2]] - origin));
  }
  return six_volume / 6.0;
}

MeshIntegrals integrate_mesh(const std::vector<Eigen::Vector3d>& positions,
                             const Triangles& triangles) {
  // Tetrahedra are taken against the bounding-box centre, not the origin, so
  // that a body far from the origin loses no precision.
  Eigen::Vector3d lo = positions.front(), hi = positions.front();
  for (const Eigen::Vector3d& p : positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3d origin = 0.5 * (lo + hi);

  MeshIntegrals out;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  double twice_area = 0, six_volume = 0;
  for (const std::array<uint32_t, 3>& t : triangles) {
    if (is_degenerate(positions, t)) ++out.degenerate_triangles;
    const Eigen::Vector3d a = positions[t[0]] - origin;
    const Eigen::Vector3d b = positions[t[1]] - origin;
    const Eigen::Vector3d c = positions[t[2]] - origin;
    twice_area += (b - a).cross(c - a).norm();
    const double tet6 = a.dot(b.cross(c));  // 6 x signed tetrahedron volume
    six_volume += tet6;
    moment += tet6 * (a + b + c);  // centroid (0 + a + b + c) / 4
  }
  out.area = 0.5 * twice_area;
  out.volume = six_volume / 6.0;
  out.centre_of_mass =
      six_volume != 0.0 ? Eigen::Vector3d(origin + moment / (4.0 * six_volume)) : origin;
  return out;
}

std::vector<Eigen::Vector3d> area_weighted_normal_sums(
    const std::vector<Eigen::Vector3d>& positions, const Triangles& triangles) {
  std::vector<Eigen::Vector3d> sums(positions.size(), Eigen::Vector3d::Zero());
  for (const std::array<uint32_t, 3>& t : triangles) {
    const Eigen::Vector3d& a = positions[t[0]];
    const Eigen::Vector3d n = (positions[t[1]] - a).cross(positions[t[2]] - a);
    for (uint32_t v : t) sums[v] += n;
  }
  return sums;
}

std::vector<double> vertex_areas(const std::vector<Eigen::Vector3d>& positions,
                                 const Triangles& triangles, const Progress& progress) {
  std::vector<double> area = filled_checked(positions.size(), 0.0, progress);
  for (size_t i = 0; i < triangles.size(); ++i) {
    progress.check_every(i);
    const auto& t = triangles[i];
    const Eigen::Vector3d& a = positions[t[0]];
    const double third = (positions[t[1]] - a).cross(positions[t[2]] - a).norm() / 6.0;
    for (uint32_t v : t) area[v] += third;
  }
  return area;
}

}  // namespace seat
