// The printable solid's geometry (docs/solid.md): every library seat's solid
// checked again pair by pair with the seat validity's exact triangle test
// (no sweep, no shortcut), the checks themselves on meshes built to fail
// them, the curvature limit on cylinders of known radius, and the offset
// directions where a mean normal would fold. Internal: links the core's
// objects, not just seat.h.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "body/manikin.h"
#include "body/pose_library.h"
#include "core/error.h"
#include "geometry/exact_triangles.h"
#include "geometry/triangle_geometry.h"
#include "importance/importance_settings.h"
#include "optimize/optimize_params.h"
#include "pipeline/generate_seat.h"
#include "solid/seat_solid.h"
#include "solid/solid_check.h"
#include "solid/thicken.h"

// Last: cmocka defines a macro named fail(), which seat::fail also uses.
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
extern "C" {
#include <cmocka.h>
}

using Eigen::Vector3d;
using seat::TriangleMesh;

namespace {

// SEAT_TEST_QUICK (CI's memory and sanitizer runs): every fourth pose.
bool quick_run() {
  const char* quick = std::getenv("SEAT_TEST_QUICK");
  return quick != nullptr && quick[0] != '\0' && std::string(quick) != "0";
}

int shared_vertices(const std::array<uint32_t, 3>& a, const std::array<uint32_t, 3>& b) {
  int n = 0;
  for (uint32_t x : a)
    for (uint32_t y : b) n += x == y;
  return n;
}

// Pairs that share no vertex and meet, by the seat's own test (the exact
// one, geometry/exact_triangles.h) over every pair: what the solid's sweep
// must have ruled out.
uint64_t brute_force_crossings(const TriangleMesh& m) {
  uint64_t crossings = 0;
  for (size_t i = 0; i < m.triangles.size(); ++i)
    for (size_t j = i + 1; j < m.triangles.size(); ++j) {
      const auto &a = m.triangles[i], &b = m.triangles[j];
      if (shared_vertices(a, b) != 0) continue;
      seat::IndexedTriangle ta, tb;
      for (int k = 0; k < 3; ++k) {
        ta.ids[k] = a[k];
        ta.p[k] = m.vertices[a[k]];
        tb.ids[k] = b[k];
        tb.p[k] = m.vertices[b[k]];
      }
      crossings += seat::triangles_meet_exact(ta, tb);
    }
  return crossings;
}

// The seats a host gets from seat_generate with its defaults (optimised),
// for the advanced and the initial model.
std::vector<seat::SeatGrid> default_seats() {
  std::vector<seat::SeatGrid> out;
  size_t index = 0;
  for (const seat::NamedPose& pose : seat::named_poses()) {
    if (quick_run() && index++ % 4 != 0) continue;
    seat::ManikinInput in;
    in.pose = pose.id;
    const seat::PosedBody body = seat::make_manikin(in);
    seat_importance_params_t ip;
    seat_importance_params_init(&ip);
    const seat::ImportanceMap map = seat::compute_importance_map(
        body, seat::validate_importance_params(ip, body), seat::Progress{});
    for (uint32_t model : {SEAT_MODEL_ADVANCED, SEAT_MODEL_INITIAL}) {
      seat_generate_params_t gp;
      seat_generate_params_init(&gp);
      gp.model = model;
      seat::SeatSettings settings;
      settings.fit = seat::validate_generate_params(gp, body);
      settings.optimize = seat::validate_optimize_params(gp, body, settings.fit.min_edge_length);
      settings.subdivide.enabled = false;  // the grid itself: what the solid thickens
      settings.metrics = seat::metrics_settings_for(body, settings.fit);
      try {
        out.push_back(seat::generate_seat(body, &map, settings, seat::Progress{}).grid);
      } catch (const seat::Error& e) {
        if (e.status() != SEAT_ERR_UNSUPPORTED_POSE) throw;
      }
    }
  }
  return out;
}

// Every seat gets a solid (10 mm, or the largest it takes when less), and
// that solid is closed, faces out, and has no crossing pair by brute force.
void every_seat_has_a_sound_solid(void**) {
  const std::vector<seat::SeatGrid> seats = default_seats();
  assert_true(seats.size() >= 8);
  for (const seat::SeatGrid& grid : seats) {
    const double largest = seat::largest_solid_thickness(grid, 1.0);
    assert_true(largest > 0.005);  // 8.8 mm at the least (legs_on_footrest)
    const seat::SeatSolid solid = seat::make_seat_solid(grid, std::min(0.01, largest), 1.0);
    const seat::SolidDefects d = seat::check_solid(solid.mesh);
    if (!d.sound()) fail_msg("%s", d.words().c_str());
    assert_int_equal(brute_force_crossings(solid.mesh), 0);
    assert_true(solid.volume > 0);
    // The largest is accepted; half again as much is not, where the surface
    // bends away from the body within its size (the initial model's strip
    // hardly does: its largest is the search's cap, the size).
    (void)seat::make_seat_solid(grid, largest, 1.0);
    const TriangleMesh surface = seat::seat_surface_mesh(grid);
    Eigen::AlignedBox3d box;
    for (const Vector3d& v : surface.vertices) box.extend(v);
    const double radius =
        seat::tightest_bend(surface, seat::offset_directions(surface).offset).radius;
    if (radius > box.diagonal().norm()) continue;
    bool refused = false;
    try {
      (void)seat::make_seat_solid(grid, 1.5 * largest, 1.0);
    } catch (const seat::Error& e) {
      refused = e.status() == SEAT_ERR_OUT_OF_RANGE &&
                std::string(e.what()).find("the largest that works is") != std::string::npos;
    }
    assert_true(refused);
  }
}

TriangleMesh tetrahedron(const Vector3d& shift) {
  TriangleMesh m;
  m.vertices = {Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(0, 0, 1)};
  for (Vector3d& v : m.vertices) v += shift;
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  return m;
}

void append(TriangleMesh& to, const TriangleMesh& from) {
  const uint32_t n = static_cast<uint32_t>(to.vertices.size());
  to.vertices.insert(to.vertices.end(), from.vertices.begin(), from.vertices.end());
  for (auto t : from.triangles) to.triangles.push_back({t[0] + n, t[1] + n, t[2] + n});
}

// Each check fails on the mesh made to fail it, and only there.
void checks_catch_what_they_name(void**) {
  const TriangleMesh tet = tetrahedron(Vector3d::Zero());
  assert_true(seat::check_solid(tet).sound());
  assert_true(std::abs(seat::enclosed_volume(tet) - 1.0 / 6) < 1e-15);
  TriangleMesh two = tet;
  append(two, tetrahedron(Vector3d(0.2, 0.2, 0.2)));  // interpenetrating, no shared vertex
  assert_true(seat::check_solid(two).intersecting_pairs > 0);
  TriangleMesh apart = tet;
  append(apart, tetrahedron(Vector3d(3, 0, 0)));
  assert_true(seat::check_solid(apart).sound());
  TriangleMesh open = tet;
  open.triangles.pop_back();
  assert_int_equal(seat::check_solid(open).unpaired_edges, 3);
  // Two tetrahedra sharing one vertex: closed, but pinched there.
  TriangleMesh bow = tet;
  bow.vertices.push_back(Vector3d(-1, 0, 0));
  bow.vertices.push_back(Vector3d(0, -1, 0));
  bow.vertices.push_back(Vector3d(0, 0, -1));
  bow.triangles.push_back({0, 4, 5});
  bow.triangles.push_back({0, 6, 4});
  bow.triangles.push_back({4, 6, 5});
  bow.triangles.push_back({0, 5, 6});
  const seat::SolidDefects pinched = seat::check_solid(bow);
  assert_int_equal(pinched.pinched_vertices, 1);
  assert_int_equal(pinched.unpaired_edges, 0);
  assert_int_equal(pinched.intersecting_pairs, 0);
  // A shared edge folded flat onto its neighbour: the apex pushed into the
  // opposite face's plane, on the same side.
  TriangleMesh folded = tet;
  folded.vertices[3] = Vector3d(0.2, 0.2, 0);
  assert_true(seat::check_solid(folded).intersecting_pairs > 0);
  // Sharing one vertex: crossing (the second one's far edge pierces the
  // first) and not crossing.
  TriangleMesh fan;
  fan.vertices = {Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(0.3, 0.3, -1),
                  Vector3d(0.3, 0.3, 1)};
  fan.triangles = {{0, 1, 2}, {0, 3, 4}};
  assert_int_equal(seat::check_solid(fan).intersecting_pairs, 1);
  fan.vertices[3] = Vector3d(-0.3, -0.3, -1);
  fan.vertices[4] = Vector3d(-0.3, -0.3, 1);
  assert_int_equal(seat::check_solid(fan).intersecting_pairs, 0);
  // Coplanar and sharing one vertex: overlapping sectors, then apart.
  fan.vertices[3] = Vector3d(0.5, 0.1, 0);
  fan.vertices[4] = Vector3d(0.1, 0.5, 0);
  assert_int_equal(seat::check_solid(fan).intersecting_pairs, 1);
  fan.vertices[3] = Vector3d(-0.5, -0.1, 0);
  fan.vertices[4] = Vector3d(-0.1, -0.5, 0);
  assert_int_equal(seat::check_solid(fan).intersecting_pairs, 0);
}

// A strip of a cylinder of radius r around the y axis, facing out (bent
// away from the side it faces, as a seat's edge is) or in.
TriangleMesh cylinder_strip(double r, bool facing_out, int segments) {
  TriangleMesh m;
  for (int i = 0; i <= segments; ++i) {
    const double a = -1.0 + 2.0 * i / segments;  // radians
    for (double y : {0.0, 0.3}) m.vertices.push_back(Vector3d(r * std::sin(a), y, r * std::cos(a)));
  }
  for (uint32_t i = 0; i < static_cast<uint32_t>(segments); ++i) {
    const uint32_t a = 2 * i, b = 2 * i + 1, c = 2 * i + 3, d = 2 * i + 2;
    if (!facing_out) {
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({a, c, d});
    } else {
      m.triangles.push_back({a, c, b});
      m.triangles.push_back({a, d, c});
    }
  }
  return m;
}

void curvature_limits_the_thickness(void**) {
  for (double r : {0.02, 0.1}) {
    const TriangleMesh out = cylinder_strip(r, true, 40);
    const seat::OffsetDirections dirs = seat::offset_directions(out);
    const seat::TightestBend bend = seat::tightest_bend(out, dirs.offset);
    // The discrete radius of a fine tessellation is the radius (chord error).
    if (!(std::abs(bend.radius - r) < 0.01 * r)) fail_msg("r %g: bend %g", r, bend.radius);
    const seat::SolidDefects below = seat::check_solid(seat::thicken(out, dirs.offset, 0.9 * r));
    assert_true(below.sound());
    assert_int_equal(brute_force_crossings(seat::thicken(out, dirs.offset, 0.9 * r)), 0);
    const TriangleMesh in = cylinder_strip(r, false, 40);
    const seat::OffsetDirections in_dirs = seat::offset_directions(in);
    assert_true(std::isinf(seat::tightest_bend(in, in_dirs.offset).radius));
    const seat::SolidDefects thick = seat::check_solid(seat::thicken(in, in_dirs.offset, 3 * r));
    assert_true(thick.sound());
  }
  // A flat plate, 0.4 x 0.3 m facing up, moves straight down: its volume
  // is area x thickness.
  TriangleMesh plate;
  plate.vertices = {Vector3d(0, 0, 0),   Vector3d(0.2, 0, 0),   Vector3d(0.4, 0, 0),
                    Vector3d(0, 0.3, 0), Vector3d(0.2, 0.3, 0), Vector3d(0.4, 0.3, 0)};
  plate.triangles = {{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}};
  const TriangleMesh slab = seat::thicken(plate, seat::offset_directions(plate).offset, 0.01);
  assert_true(seat::check_solid(slab).sound());
  assert_true(std::abs(seat::enclosed_volume(slab) - 0.01 * 0.12) < 1e-15);
  for (size_t v = 6; v < 12; ++v) assert_true(slab.vertices[v].z() == -0.01);
}

// Where two triangles of a quad fold sharply the mean normal can point
// behind one of them; the offset direction never does, and a fan whose
// normals surround the origin has none.
void offset_directions_leave_every_face(void**) {
  TriangleMesh fold;
  fold.vertices = {Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(1, 1, 0), Vector3d(0, 1, 0),
                   Vector3d(0.5, 0.5, -0.05)};
  // A fan around vertex 4, each triangle tilted differently.
  fold.triangles = {{4, 0, 1}, {4, 1, 2}, {4, 2, 3}, {4, 3, 0}};
  fold.vertices[2].z() = 2.0;  // one corner pulled far up: a sharp fold
  const seat::OffsetDirections dirs = seat::offset_directions(fold);
  assert_int_equal(dirs.stuck_vertex, seat::OffsetDirections::kNoVertex);
  for (const auto& t : fold.triangles) {
    const Vector3d n = (fold.vertices[t[1]] - fold.vertices[t[0]])
                           .cross(fold.vertices[t[2]] - fold.vertices[t[0]]);
    assert_true(dirs.offset[4].dot(n) > 0);
  }
  TriangleMesh both_ways;
  both_ways.vertices = {Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0)};
  both_ways.triangles = {{0, 1, 2}, {0, 2, 1}};
  assert_int_equal(seat::offset_directions(both_ways).stuck_vertex, 0);
}

void segment_test_is_closed(void**) {
  const Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  assert_true(
      seat::segment_meets_triangle(Vector3d(0.2, 0.2, -1), Vector3d(0.2, 0.2, 1), a, b, c, 1e-12));
  assert_false(
      seat::segment_meets_triangle(Vector3d(0.8, 0.8, -1), Vector3d(0.8, 0.8, 1), a, b, c, 1e-12));
  assert_true(seat::segment_meets_triangle(Vector3d(0.5, 0.5, -1), Vector3d(0.5, 0.5, 1), a, b, c,
                                           1e-12));  // through the edge: touching counts
  assert_false(
      seat::segment_meets_triangle(Vector3d(0.2, 0.2, 0.1), Vector3d(0.2, 0.2, 1), a, b, c, 1e-12));
  assert_true(seat::segment_meets_triangle(Vector3d(-1, 0.2, 0), Vector3d(2, 0.2, 0), a, b, c,
                                           1e-12));  // in the plane, across
  assert_false(seat::segment_meets_triangle(Vector3d(-1, 2, 0), Vector3d(2, 2, 0), a, b, c, 1e-12));
}

}  // namespace

int main() {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(every_seat_has_a_sound_solid),
      cmocka_unit_test(checks_catch_what_they_name),
      cmocka_unit_test(curvature_limits_the_thickness),
      cmocka_unit_test(offset_directions_leave_every_face),
      cmocka_unit_test(segment_test_is_closed),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
