// Contact pressure per vertex (docs/metrics.md, "Contact pressure per vertex").
#include "metrics/contact_pressure.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>

#include "core/checked_fill.h"
#include "core/error.h"

namespace seat {
namespace {

// Barycentric coordinates of p, a point of triangle (a, b, c) up to
// rounding: clamped to the triangle and summing to 1.
std::array<double, 3> barycentric(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double twice_area = n.squaredNorm();
  if (!(twice_area > 0)) return {1.0 / 3, 1.0 / 3, 1.0 / 3};
  std::array<double, 3> w = {(b - p).cross(c - p).dot(n) / twice_area,
                             (c - p).cross(a - p).dot(n) / twice_area, 0.0};
  w[0] = std::clamp(w[0], 0.0, 1.0);
  w[1] = std::clamp(w[1], 0.0, 1.0 - w[0]);
  w[2] = 1.0 - w[0] - w[1];
  return w;
}

}  // namespace

std::vector<double> body_contact_pressure(const std::vector<BedContact>& contacts,
                                          size_t body_vertices, const Progress& progress) {
  std::vector<double> pressure = filled_checked(body_vertices, 0.0, progress);
  for (size_t i = 0; i < contacts.size(); ++i) {
    progress.check_every(i);
    const BedContact& c = contacts[i];
    if (c.vertex >= body_vertices)
      fail(SEAT_ERR_INTERNAL, "contact pressure: vertex %u of %zu", c.vertex, body_vertices);
    pressure[c.vertex] = c.pressure;
  }
  return pressure;
}

std::vector<double> splat_contact_pressure(const std::vector<BedContact>& contacts,
                                           const SeatSurface& surface, size_t seat_vertices,
                                           const Progress& progress) {
  std::vector<double> force(seat_vertices, 0.0), area(seat_vertices, 0.0);
  for (size_t i = 0; i < contacts.size(); ++i) {
    progress.check_every(i);
    const BedContact& c = contacts[i];
    const std::array<uint32_t, 3>& t = surface.corners(c.triangle);
    const std::array<double, 3> w =
        barycentric(c.point, surface.vertex(t[0]), surface.vertex(t[1]), surface.vertex(t[2]));
    for (int k = 0; k < 3; ++k) {
      if (t[k] >= seat_vertices)
        fail(SEAT_ERR_INTERNAL, "contact pressure: seat vertex %u of %zu", t[k], seat_vertices);
      force[t[k]] += w[k] * c.pressure * c.area;
      area[t[k]] += w[k] * c.area;
    }
  }
  std::vector<double> pressure(seat_vertices, 0.0);
  for (size_t v = 0; v < seat_vertices; ++v)
    if (area[v] > 0) pressure[v] = force[v] / area[v];
  return pressure;
}

}  // namespace seat
