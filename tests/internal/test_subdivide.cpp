// The weighted fitting (docs/subdivide.md): the stencils against
// OpenSubdiv's own limit evaluation (Bfr) and a planar grid, the refined
// cage's limit surface against the grid's, a fit to a known cylinder, locked
// vertices, determinism, and the both-diagonal intersection test against a
// brute force over every triangle pair.
// Internal: links the core's objects, not just seat.h.
#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/bfr/surface.h>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "geometry/exact_triangles.h"
#include "geometry/triangle_geometry.h"
#include "grid/triangulated_validity.h"
#include "subdivide/cage_system.h"
#include "subdivide/control_cage.h"
#include "subdivide/grid_topology.h"
#include "subdivide/limit_stencils.h"
#include "subdivide/smooth_seat.h"
#include "subdivide/surface_sampler.h"
#include "subdivide/weighted_fit.h"

// Last: cmocka defines a macro named fail(), which seat::fail also uses.
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
extern "C" {
#include <cmocka.h>
}

using Eigen::Vector3d;

namespace {

// A rows x cols grid of faces over [0, rows h] x [0, cols h], z from f.
template <class Height>
seat::SeatGrid height_grid(uint32_t rows, uint32_t cols, double h, Height f) {
  seat::SeatGrid g;
  g.rows = rows;
  g.cols = cols;
  for (uint32_t r = 0; r <= rows; ++r)
    for (uint32_t c = 0; c <= cols; ++c) g.vertices.emplace_back(r * h, c * h, f(r * h, c * h));
  g.faces.assign(size_t{rows} * cols, seat::GridFace());
  for (seat::GridFace& face : g.faces) face.kind = SEAT_FACE_SUPPORT;
  return g;
}

Vector3d apply(const seat::SparseRows& a, Eigen::Index row, const std::vector<Vector3d>& x) {
  Vector3d out = Vector3d::Zero();
  for (seat::SparseRows::InnerIterator it(a, row); it; ++it) out += it.value() * x[it.col()];
  return out;
}

void planar_grid_stays_planar(void**) {
  const Vector3d n = Vector3d(0.2, -0.3, 1.0).normalized();
  const seat::SeatGrid g = height_grid(
      5, 4, 0.1, [&](double x, double y) { return (0.7 - n.x() * x - n.y() * y) / n.z(); });
  const std::vector<seat::LimitLocation> at = seat::grid_sample_locations(5, 4, 4);
  const seat::LimitStencils s = seat::limit_stencils(5, 4, at);
  assert_int_equal(s.position.rows(), static_cast<Eigen::Index>(at.size()));
  for (Eigen::Index k = 0; k < s.position.rows(); ++k) {
    const Vector3d p = apply(s.position, k, g.vertices);
    assert_true(std::abs(n.dot(p) - 0.7) < 1e-12);  // on the plane
    const Vector3d m = apply(s.ds, k, g.vertices).cross(apply(s.dt, k, g.vertices));
    assert_true(m.normalized().dot(n) > 1 - 1e-12);  // its normal
  }
}

// Bfr::Surface evaluates the same limit surface by a separate path.
void stencils_match_opensubdiv_evaluation(void**) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-0.03, 0.03), unit(0.0, 1.0);
  const uint32_t rows = 4, cols = 3;
  seat::SeatGrid g = height_grid(rows, cols, 0.1, [&](double, double) { return jitter(rng); });
  for (Vector3d& v : g.vertices) v += Vector3d(jitter(rng), jitter(rng), 0);
  std::vector<seat::LimitLocation> at;
  for (int k = 0; k < 200; ++k)
    at.push_back({static_cast<uint32_t>(k % (rows * cols)), unit(rng), unit(rng)});
  const seat::LimitStencils s = seat::limit_stencils(rows, cols, at);
  std::unique_ptr<OpenSubdiv::Far::TopologyRefiner> refiner = seat::grid_refiner(rows, cols);
  OpenSubdiv::Bfr::RefinerSurfaceFactory<> factory(*refiner);
  std::vector<double> points;
  for (const Vector3d& v : g.vertices) points.insert(points.end(), {v.x(), v.y(), v.z()});
  double worst = 0;
  for (size_t k = 0; k < at.size(); ++k) {
    OpenSubdiv::Bfr::Surface<double> surface;
    assert_true(factory.InitVertexSurface(static_cast<int>(at[k].face), &surface));
    std::vector<double> patch(3 * surface.GetNumPatchPoints());
    surface.PreparePatchPoints(points.data(), 3, patch.data(), 3);
    const double uv[2] = {at[k].s, at[k].t};
    double p[3], du[3], dv[3];
    surface.Evaluate(uv, patch.data(), 3, p, du, dv);
    worst = std::max(worst, (apply(s.position, k, g.vertices) - Vector3d(p[0], p[1], p[2])).norm());
    worst = std::max(worst, (apply(s.ds, k, g.vertices) - Vector3d(du[0], du[1], du[2])).norm());
    worst = std::max(worst, (apply(s.dt, k, g.vertices) - Vector3d(dv[0], dv[1], dv[2])).norm());
  }
  assert_true(worst < 1e-12);
}

void refined_cage_keeps_the_limit_surface(void**) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  const seat::SeatGrid g = height_grid(5, 3, 0.1, [&](double, double) { return jitter(rng); });
  const seat::ControlCage cage = seat::make_control_cage(g, true);
  assert_int_equal(cage.grid.rows, 10);
  assert_int_equal(cage.grid.cols, 6);
  const seat::SurfaceSampler on_grid(5, 3, 4), on_cage(10, 6, 2);
  std::vector<Vector3d> a, b, na, nb;
  on_grid.evaluate(g.vertices, a, na);
  on_cage.evaluate(cage.grid.vertices, b, nb);
  assert_int_equal(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) assert_true((a[k] - b[k]).norm() < 1e-12);
}

// A cylinder of radius R along y above a flat cage: its underside is the
// target; the fitted surface must come within a few millimetres of it away
// from the cage's edges.
struct CylinderBody {
  std::vector<Vector3d> positions, normals;
  std::vector<double> importance, area;
};

CylinderBody cylinder(double radius, double axis_z, double x0, double y0, double y1) {
  CylinderBody b;
  for (int i = -40; i <= 40; ++i) {
    const double angle = i * 0.6 / 40;  // +-34 degrees about the lowest line
    for (int j = 0; j <= 40; ++j) {
      const double y = y0 + (y1 - y0) * j / 40;
      const Vector3d n(std::sin(angle), 0, -std::cos(angle));
      b.positions.push_back(Vector3d(x0, y, axis_z) + radius * n);
      b.normals.push_back(n);
      b.importance.push_back(1000);
      b.area.push_back(1e-4);
    }
  }
  return b;
}

seat::SubdivideSettings test_settings(size_t vertices) {
  seat::SubdivideSettings s;
  s.softness.assign(vertices, 0.03);
  s.iterations = 12;
  return s;
}

void fit_converges_to_a_cylinder(void**) {
  const seat::SeatGrid g = height_grid(6, 6, 0.1, [](double, double) { return 0.0; });
  const CylinderBody body = cylinder(0.5, 0.55, 0.3, 0.1, 0.5);
  const seat::FitBody fb{&body.positions, &body.normals, &body.importance, &body.area};
  const seat::SubdivideSettings s = test_settings(body.positions.size());
  seat::SmoothSeatFitter fitter(g, fb, s);
  const seat::CageFit fit = fitter.fit();
  assert_false(fit.solver_failed);
  assert_true(fit.distance_before > 0.02);
  const seat::SmoothSurface surface = fitter.surface(fit.vertices);
  double worst = 0;
  for (const Vector3d& p : surface.mesh.vertices) {
    if (p.x() < 0.15 || p.x() > 0.45 || p.y() < 0.15 || p.y() > 0.45) continue;
    const Vector3d axis(0.3, p.y(), 0.55);
    worst = std::max(worst, std::abs((p - axis).norm() - 0.5));
  }
  print_message("cylinder: weighted distance %.2f -> %.2f mm, worst inner sample %.2f mm\n",
                1000 * fit.distance_before, 1000 * fit.distance_after, 1000 * worst);
  // Stated tolerances: within 1 mm of the cylinder away from the cage's
  // edges; 4 mm RMS over every loaded vertex, those out to the cage's rim
  // included, where the limit surface pulls away from its boundary vertices.
  assert_true(fit.distance_after < 0.004);
  assert_true(worst < 0.001);
}

void locked_vertices_never_move(void**) {
  seat::SeatGrid g = height_grid(6, 6, 0.1, [](double, double) { return 0.0; });
  for (uint32_t c = 0; c < g.cols; ++c) g.faces[c].kind = SEAT_FACE_GROUND;  // a ground ring
  const CylinderBody body = cylinder(0.5, 0.55, 0.3, 0.0, 0.6);
  const seat::FitBody fb{&body.positions, &body.normals, &body.importance, &body.area};
  seat::SmoothSeatFitter fitter(g, fb, test_settings(body.positions.size()));
  const seat::CageFit fit = fitter.fit();
  const seat::ControlCage& cage = fitter.cage();
  size_t locked = 0, moved = 0;
  for (size_t v = 0; v < fit.vertices.size(); ++v) {
    if (cage.locked[v]) {
      ++locked;
      assert_memory_equal(fit.vertices[v].data(), cage.grid.vertices[v].data(), 3 * sizeof(double));
    } else if ((fit.vertices[v] - cage.grid.vertices[v]).norm() > 1e-3) {
      ++moved;
    }
  }
  assert_int_equal(locked, 4 * 12);  // the refined cage's outer loop
  assert_true(moved > 20);
  const seat::SmoothSurface surface = fitter.surface(fit.vertices);
  for (size_t k = 0; k < surface.locked.size(); ++k)
    if (surface.locked[k]) assert_true(std::abs(surface.mesh.vertices[k].z()) < 1e-15);
}

void same_input_same_bytes(void**) {
  const seat::SeatGrid g = height_grid(6, 5, 0.1, [](double x, double) { return 0.02 * x; });
  const CylinderBody body = cylinder(0.4, 0.47, 0.3, 0.1, 0.4);
  const seat::FitBody fb{&body.positions, &body.normals, &body.importance, &body.area};
  const seat::SubdivideSettings s = test_settings(body.positions.size());
  seat::SmoothSeatFitter a(g, fb, s), b(g, fb, s);
  const seat::CageFit fa = a.fit(), fb2 = b.fit();
  assert_int_equal(fa.vertices.size(), fb2.vertices.size());
  assert_memory_equal(fa.vertices.data(), fb2.vertices.data(),
                      fa.vertices.size() * sizeof(Vector3d));
}

// Every pair of triangles of both splits of every pair of quads, by the exact
// pair test alone: what the broad phase of find_triangulated_intersections
// must agree with.
uint32_t brute_force_pairs(const std::vector<Vector3d>& x, const std::array<uint32_t, 4>& p,
                           const std::array<uint32_t, 4>& q) {
  static const int kTri[4][3] = {{0, 1, 2}, {0, 2, 3}, {0, 1, 3}, {1, 2, 3}};
  auto triangle = [&](const std::array<uint32_t, 4>& quad, const int* corners) {
    seat::IndexedTriangle t;
    for (int k = 0; k < 3; ++k) {
      t.ids[k] = quad[corners[k]];
      t.p[k] = x[t.ids[k]];
    }
    return t;
  };
  uint32_t hits = 0;
  for (const auto& a : kTri)
    for (const auto& b : kTri) hits += seat::triangles_meet_exact(triangle(p, a), triangle(q, b));
  return hits;
}

void intersection_sweep_agrees_with_brute_force(void**) {
  std::mt19937_64 rng(11);
  uint64_t found = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::normal_distribution<double> bump(0.0, trial < 20 ? 0.01 : 0.06);
    seat::SeatGrid g = height_grid(6, 6, 0.05, [](double x, double y) { return 0.3 * x * y; });
    for (Vector3d& v : g.vertices) v += Vector3d(bump(rng), bump(rng), bump(rng));
    std::vector<std::array<uint32_t, 4>> quads;
    for (uint32_t r = 0; r < g.rows; ++r)
      for (uint32_t c = 0; c < g.cols; ++c) quads.push_back(g.quad(r, c));
    const seat::TriangulatedIntersections fast =
        seat::find_triangulated_intersections(g.vertices, quads);
    uint64_t pairs = 0, triangle_pairs = 0;
    for (size_t a = 0; a < quads.size(); ++a)
      for (size_t b = a + 1; b < quads.size(); ++b) {
        const uint32_t hits = brute_force_pairs(g.vertices, quads[a], quads[b]);
        pairs += hits > 0;
        triangle_pairs += hits;
      }
    assert_int_equal(fast.face_pairs, pairs);
    found += pairs;
    if (trial < 20) continue;
    // The rough half: the exact counts agree pair by pair, not just in total.
    uint64_t self = 0;
    for (const auto& q : quads) {
      const seat::TriangulatedIntersections one =
          seat::find_triangulated_intersections(g.vertices, {q});
      self += one.triangle_pairs;
    }
    assert_int_equal(fast.triangle_pairs, triangle_pairs + self);
  }
  assert_true(found > 0);  // the rough half of the trials does fold
  // A flat regular grid: nothing meets but where it shares.
  const seat::SeatGrid flat = height_grid(8, 8, 0.05, [](double, double) { return 0.0; });
  std::vector<std::array<uint32_t, 4>> quads;
  for (uint32_t r = 0; r < flat.rows; ++r)
    for (uint32_t c = 0; c < flat.cols; ++c) quads.push_back(flat.quad(r, c));
  assert_int_equal(seat::find_triangulated_intersections(flat.vertices, quads).face_pairs, 0);
}

}  // namespace

int main() {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(planar_grid_stays_planar),
      cmocka_unit_test(stencils_match_opensubdiv_evaluation),
      cmocka_unit_test(refined_cage_keeps_the_limit_surface),
      cmocka_unit_test(fit_converges_to_a_cylinder),
      cmocka_unit_test(locked_vertices_never_move),
      cmocka_unit_test(same_input_same_bytes),
      cmocka_unit_test(intersection_sweep_agrees_with_brute_force),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
