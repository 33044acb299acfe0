// The elastic bed's friction (docs/metrics.md, "Friction"): a block resting
// on a plane tilted by alpha sticks while tan(alpha) is within Coulomb's
// coefficient, and then sinks straight down by the closed form; steeper, or
// without friction, it slides. Internal: links the core's objects.
#include <array>
#include <cmath>
#include <vector>

#include "geometry/body_proximity.h"
#include "geometry/seat_surface_query.h"
#include "metrics/elastic_bed.h"

// Last: cmocka's header has no C++ linkage guard.
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
extern "C" {
#include <cmocka.h>
}

using Eigen::Vector3d;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kWeight = 700.0;     // N
constexpr double kStiffness = 2.5e5;  // N/m^3, the bed's default
constexpr double kSide = 0.3;         // m, the block's square underside
constexpr double kGap = 0.001;        // m, between the underside and the plane
constexpr int kSamples = 31;          // per side of the underside
constexpr int kCells = 4;             // quads per side of a seat's plane

// The plane z = x tan(alpha), 2 m square, its quads facing up.
seat::SeatSurface tilted_plane(double alpha) {
  seat::QuadSurface q;
  for (int k = 0; k <= kCells; ++k)
    for (int j = 0; j <= kCells; ++j) {
      const double x = -1.0 + 2.0 * j / kCells, y = -1.0 + 2.0 * k / kCells;
      q.vertices.emplace_back(x, y, x * std::tan(alpha));
    }
  auto at = [](int k, int j) { return static_cast<uint32_t>(k * (kCells + 1) + j); };
  for (int k = 0; k < kCells; ++k)
    for (int j = 0; j < kCells; ++j)
      q.quads.push_back({at(k, j), at(k, j + 1), at(k + 1, j + 1), at(k + 1, j)});
  q.floor_z = -2.0;
  return seat::SeatSurface(q);
}

struct Block {
  std::vector<Vector3d> positions;
  std::vector<double> area;
  Vector3d centre;
};

// The block's underside lies parallel to the plane, kGap above it, and its
// centre of mass 0.1 m straight above the underside's centre, so the
// springs' force and friction's meet on its vertical: it sinks without
// tipping (were friction's own torque left out, it would tip).
Block block_on(double alpha) {
  Block b;
  const Vector3d u(std::cos(alpha), 0, std::sin(alpha)), v(0, 1, 0);
  const Vector3d n(-std::sin(alpha), 0, std::cos(alpha));
  for (int k = 0; k < kSamples; ++k)
    for (int j = 0; j < kSamples; ++j) {
      const double s = kSide * (j / (kSamples - 1.0) - 0.5),
                   t = kSide * (k / (kSamples - 1.0) - 0.5);
      b.positions.push_back(s * u + t * v + kGap * n);
    }
  b.area.assign(b.positions.size(), kSide * kSide / b.positions.size());
  b.centre = kGap * n + Vector3d(0, 0, 0.1);
  return b;
}

seat::ElasticBedResult settle_block(const seat::SeatSurface& seat, const Block& b,
                                    double friction) {
  const seat::Progress progress;
  const seat::BodyProximity proximity(seat, b.positions, 0.1, 0.2, progress);
  seat::ElasticBedSettings s;
  s.friction = friction;
  const std::vector<double> stiffness(b.positions.size(), kStiffness);
  return seat::settle_on_elastic_bed(b.positions, stiffness, b.area, b.centre, kWeight, seat,
                                     proximity, s, progress);
}

seat::ElasticBedResult settle(double alpha, double friction) {
  return settle_block(tilted_plane(alpha), block_on(alpha), friction);
}

// Sticking on the slope, the block sinks straight down by s: the springs
// shorten by s cos(alpha) - gap and their vertical force k A delta cos(alpha)
// carries the weight, so the load is W / cos(alpha) and friction takes
// W tan(alpha).
void test_block_sticks_on_a_gentle_slope(void** state) {
  (void)state;
  for (double degrees : {0.0, 10.0, 20.0}) {
    const double alpha = degrees * kPi / 180;
    const seat::ElasticBedResult r = settle(alpha, 0.5);
    print_message("# %.0f degrees: sink %.6f load %.3f share %.4f peak %.1f rotation %.2e\n",
                  degrees, r.sink, r.load, r.friction_share, r.peak_pressure, r.rotation);
    const double delta = kWeight / (kStiffness * kSide * kSide * std::cos(alpha));
    assert_true(r.held);
    assert_false(r.slid);
    assert_false(r.ran_away);
    assert_true(std::abs(r.sink - (kGap + delta) / std::cos(alpha)) < 1e-4);
    assert_true(std::abs(r.load - kWeight / std::cos(alpha)) < 1e-3 * kWeight);
    assert_true(std::abs(r.weight_share - 1.0) < 1e-6);
    assert_true(std::abs(r.friction_share - std::tan(alpha)) < 1e-3);
    assert_true(std::abs(r.peak_pressure - kStiffness * delta) < 1e-3 * kStiffness * delta);
    assert_true(std::abs(r.translation.x()) < 1e-9 && std::abs(r.translation.y()) < 1e-9);
    assert_true(r.rotation < 1e-6);
  }
}

// Steeper than atan(0.5) = 26.6 degrees friction cannot hold it: the bed
// lets it slide, frictionless, off the plane's low side.
void test_block_slides_on_a_steep_slope(void** state) {
  (void)state;
  const seat::ElasticBedResult r = settle(30 * kPi / 180, 0.5);
  assert_true(r.slid);
  assert_false(r.held && !r.ran_away);
  assert_true(r.friction_share > std::tan(26 * kPi / 180));
  assert_true(r.translation.x() < -0.01);  // down the slope
}

// No friction: any slope slides; a level plane still holds (nothing pushes
// sideways), as the frictionless bed always did.
void test_no_friction_slides_any_slope(void** state) {
  (void)state;
  const seat::ElasticBedResult tilted = settle(10 * kPi / 180, 0.0);
  assert_false(tilted.held && !tilted.ran_away);
  assert_false(tilted.slid);  // nothing was tried with friction
  const seat::ElasticBedResult level = settle(0.0, 0.0);
  assert_true(level.held && !level.ran_away);
  assert_true(std::abs(level.sink - (kGap + kWeight / (kStiffness * kSide * kSide))) < 1e-4);
}

// A level floor and, behind the block, a wall leaning back 30 degrees from
// vertical, its foot at x = 0.2: the block's underside rests on the floor
// and its back on the wall, both kGap off. Sinking presses the wall, which
// pushes the block forward.
seat::SeatSurface floor_and_wall() {
  seat::QuadSurface q;
  const double slope = std::tan(kPi / 6);  // metres back per metre up
  const double xs[] = {-1.0, -0.6, -0.2, 0.2, 0.2 + 0.25 * slope, 0.2 + 0.5 * slope};
  const double zs[] = {0, 0, 0, 0, 0.25, 0.5};
  for (int k = 0; k <= kCells; ++k)
    for (int j = 0; j < 6; ++j) q.vertices.emplace_back(xs[j], -1.0 + 2.0 * k / kCells, zs[j]);
  auto at = [](int k, int j) { return static_cast<uint32_t>(k * 6 + j); };
  for (int k = 0; k < kCells; ++k)
    for (int j = 0; j < 5; ++j)
      q.quads.push_back({at(k, j), at(k, j + 1), at(k + 1, j + 1), at(k + 1, j)});
  q.floor_z = -2.0;
  return seat::SeatSurface(q);
}

Block block_against_wall() {
  Block b;
  const double slope = std::tan(kPi / 6);
  const Vector3d wall_normal(-std::cos(kPi / 6), 0, std::sin(kPi / 6));
  for (int k = 0; k < kSamples; ++k)
    for (int j = 0; j < kSamples; ++j) {
      const double y = kSide * (k / (kSamples - 1.0) - 0.5);
      b.positions.emplace_back(kSide * (j / (kSamples - 1.0) - 0.5), y, kGap);
      const double z = 0.02 + 0.28 * j / (kSamples - 1.0);
      b.positions.push_back(Vector3d(0.2 + z * slope, y, z) + kGap * wall_normal);
    }
  b.area.assign(b.positions.size(), kSide * kSide / (kSamples * kSamples));
  b.centre = Vector3d(0.0, 0, 0.15);
  return b;
}

seat::ElasticBedResult settle_against_wall(double friction) {
  return settle_block(floor_and_wall(), block_against_wall(), friction);
}

// With enough friction the block sticks against the wall; with half what
// the wall's push needs, it slides forward against friction at its limit
// until the wall pushes no harder than that, and is held there.
void test_block_slides_against_friction_off_a_wall(void** state) {
  (void)state;
  const seat::ElasticBedResult stuck = settle_against_wall(0.5);
  print_message("# mu 0.5: held %d slid %d share %.4f moved %.4f %.4f sink %.4f\n", stuck.held,
                stuck.slid, stuck.friction_share, stuck.translation.x(), stuck.translation.y(),
                stuck.sink);
  assert_true(stuck.held);
  assert_false(stuck.slid);
  assert_true(stuck.friction_share > 0.02 && stuck.friction_share < 0.5);
  // The block tips forward about the pivot (the wall presses above it), so
  // its centre of mass moves by no more than that turn allows.
  assert_true(std::abs(stuck.translation.x()) <= 0.16 * stuck.rotation + 1e-9);
  const double mu = stuck.friction_share / 2;
  const seat::ElasticBedResult slid = settle_against_wall(mu);
  print_message("# mu %.4f: held %d slid %d share %.4f moved %.4f %.4f sink %.4f\n", mu, slid.held,
                slid.slid, slid.friction_share, slid.translation.x(), slid.translation.y(),
                slid.sink);
  assert_true(slid.held);
  assert_true(slid.slid);
  assert_true(std::abs(slid.friction_share - mu) < 1e-3 * mu);
  assert_true(slid.translation.x() < stuck.translation.x() - 1e-4);  // forward, off the wall
  assert_true(std::abs(slid.weight_share - 1.0) < 1e-6);
}

}  // namespace

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_block_sticks_on_a_gentle_slope),
      cmocka_unit_test(test_block_slides_on_a_steep_slope),
      cmocka_unit_test(test_no_friction_slides_any_slope),
      cmocka_unit_test(test_block_slides_against_friction_off_a_wall),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
