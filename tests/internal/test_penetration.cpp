// Penetration into a closed seat whose floor polygon stands above the body's
// lowest point (docs/metrics.md, "Penetration"): a body vertex under the
// floor polygon and behind the face over it is cut by that face, however
// thin the solid between them; and the proximity's per-cell shortcuts give
// every vertex the inside state of a query of its own. Internal: links the
// core's objects.
#include <array>
#include <cmath>
#include <vector>

#include "core/progress.h"
#include "geometry/body_proximity.h"
#include "geometry/seat_surface_query.h"
#include "metrics/seat_penetration.h"

// Last: cmocka's header has no C++ linkage guard.
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
extern "C" {
#include <cmocka.h>
}

using Eigen::Vector3d;

namespace {

constexpr double kFloor = 0.02;     // m, the floor polygon's height
constexpr double kTop = 0.05;       // m, the seat's top plate
constexpr double kSoftness = 0.03;  // m, every body vertex's

// A low closed seat: a 0.4 m square plate at kTop on walls sloping out to
// the floor rectangle (0.6 m square) at kFloor, a 4 x 4 grid facing up and
// out (towards the body), its outer ring the boundary loop.
seat::SeatSurface low_seat() {
  const double at[5] = {-0.3, -0.2, 0.0, 0.2, 0.3};
  seat::QuadSurface q;
  for (int k = 0; k <= 4; ++k)
    for (int j = 0; j <= 4; ++j) {
      const bool rim = k == 0 || k == 4 || j == 0 || j == 4;
      q.vertices.emplace_back(at[j], at[k], rim ? kFloor : kTop);
    }
  auto v = [](int k, int j) { return static_cast<uint32_t>(k * 5 + j); };
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j)
      q.quads.push_back({v(k, j), v(k, j + 1), v(k + 1, j + 1), v(k + 1, j)});
  for (int j = 0; j < 4; ++j) q.boundary.push_back(v(0, j));
  for (int k = 0; k < 4; ++k) q.boundary.push_back(v(k, 4));
  for (int j = 4; j > 0; --j) q.boundary.push_back(v(4, j));
  for (int k = 4; k > 0; --k) q.boundary.push_back(v(k, 0));
  q.closed = true;
  return seat::SeatSurface(q);
}

seat::PenetrationMeasure measure(const seat::SeatSurface& seat, const std::vector<Vector3d>& body) {
  const seat::Progress progress;
  const seat::BodyProximity proximity(seat, body, 0.1, 0.0, progress);
  const std::vector<double> softness(body.size(), kSoftness);
  return seat::measure_penetration(body, softness, seat, proximity, progress);
}

// A body that reaches 15 mm under the floor polygon: its vertex there lies
// 45 mm behind the plate, 15 mm past the softness, though outside the
// solid (the plate and the floor polygon both lie above it). Inside the
// solid (20 mm deep), above it, and beside it under the floor plane are not
// cut.
void vertex_under_the_floor_polygon_is_cut(void** state) {
  (void)state;
  const seat::SeatSurface seat = low_seat();
  assert_false(seat.inside_by_ray(Vector3d(0.01, 0.02, 0.005)));
  const std::vector<Vector3d> body = {
      {0.01, 0.02, 0.005}, {0.01, 0.02, 0.03}, {0.01, 0.02, 0.08}, {0.45, 0.02, 0.005}};
  const seat::PenetrationMeasure m = measure(seat, body);
  assert_int_equal(m.penetrating_vertices, 1);
  assert_true(std::abs(m.penetration - (kTop - 0.005 - kSoftness)) < 1e-12);
}

// Points on a lattice through, around and far under the seat: the
// proximity's inside state (shared per cell where it can be) is a single
// point's own, SeatSurface::inside at its true closest point.
void proximity_agrees_with_each_point(void** state) {
  (void)state;
  const seat::SeatSurface seat = low_seat();
  std::vector<Vector3d> body;
  for (int i = 0; i <= 24; ++i)
    for (int j = 0; j <= 6; ++j)
      for (int k = 0; k <= 40; ++k)
        body.emplace_back(-0.6 + 0.05 * i + 0.0013 * j, -0.35 + 0.11 * j,
                          -0.7 + 0.02 * k + 0.0007 * i);
  const seat::Progress progress;
  const seat::BodyProximity proximity(seat, body, 0.1, 0.0, progress);
  size_t inside = 0, cut_below = 0;
  for (size_t v = 0; v < body.size(); ++v) {
    const seat::SurfaceHit hit = seat.closest(body[v], std::numeric_limits<double>::infinity());
    const bool expected = seat.inside(body[v], hit);
    if (proximity.inside(v) != expected)
      fail_msg("vertex %zu (%g, %g, %g): proximity %d, own query %d", v, body[v].x(), body[v].y(),
               body[v].z(), proximity.inside(v), expected);
    inside += expected;
    cut_below += expected && body[v].z() < kFloor;
  }
  // Both kinds occur: the lattice tests something.
  assert_true(inside > cut_below);
  assert_true(cut_below > 100);
}

}  // namespace

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(vertex_under_the_floor_polygon_is_cut),
      cmocka_unit_test(proximity_agrees_with_each_point),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
