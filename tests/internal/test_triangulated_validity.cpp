// The triangulated validity of a quad mesh (docs/metrics.md, "Validity"):
// exact predicates, faces that share a vertex or an edge, and a hand-made
// non-planar quad pair that only a test of both diagonals catches.
// Internal: links the core's objects, not just seat.h.
#include <array>
#include <cmath>
#include <vector>

#include "geometry/exact_predicates.h"
#include "geometry/exact_triangles.h"
#include "grid/triangulated_validity.h"

// Last: cmocka's header has no C++ linkage guard.
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
extern "C" {
#include <cmocka.h>
}

using Eigen::Vector2d;
using Eigen::Vector3d;
using Quads = std::vector<std::array<uint32_t, 4>>;

namespace {

void test_orientation_is_exact(void** state) {
  (void)state;
  assert_int_equal(seat::orient3d({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 1e-300}), 1);
  assert_int_equal(seat::orient3d({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, -1e-300}), -1);
  // Exactly coplanar, far from the origin: rounding in the differences must
  // not give a sign.
  const double big = 1e8;
  assert_int_equal(seat::orient3d({big, big, big}, {big + 1, big, big + 1}, {big, big + 1, big + 1},
                                  {big + 2, big + 3, big + 5}),
                   0);
  assert_int_equal(seat::orient2d({0.5, 0.5}, {12.0, 12.0}, {24.0, 24.0}), 0);
  // One ulp off the line: the filter cannot tell, the expansion can.
  const double off = std::nextafter(24.0, 25.0);
  assert_int_equal(seat::orient2d({0.5, 0.5}, {12.0, 12.0}, {24.0, off}), 1);
}

// Three points on a line parallel to an axis make any four coplanar, in
// every order and on every axis; one ulp off the line they do not.
void test_three_on_an_axis_line(void** state) {
  (void)state;
  const Vector3d a(0.1, 0.3, 0.7), b(0.4, 0.3, 0.7), c(0.9, 0.3, 0.7), q(0.5, 0.0, 1.2);
  assert_int_equal(seat::orient3d(a, b, c, q), 0);
  assert_int_equal(seat::orient3d(q, a, b, c), 0);
  assert_int_equal(seat::orient3d(a, q, c, b), 0);
  assert_int_equal(seat::orient3d(c, b, q, a), 0);
  const auto turn = [](const Vector3d& p) { return Vector3d(p.z(), p.x(), p.y()); };
  assert_int_equal(seat::orient3d(turn(a), turn(b), turn(c), turn(q)), 0);
  assert_int_equal(seat::orient3d(turn(turn(a)), turn(turn(q)), turn(turn(b)), turn(turn(c))), 0);
  const Vector3d off(0.9, std::nextafter(0.3, 1.0), 0.7);
  const int o = seat::orient3d(a, b, off, q);
  assert_int_not_equal(o, 0);
  assert_int_equal(seat::orient3d(b, a, off, q), -o);
  assert_int_equal(seat::orient3d(q, a, b, off), -o);
}

// A flat 2 x 2 grid: neighbours share edges and vertices and lie in one
// plane, and nothing intersects.
void test_flat_grid_is_valid(void** state) {
  (void)state;
  std::vector<Vector3d> v;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j) v.emplace_back(j, k, 0);
  auto at = [](uint32_t k, uint32_t j) { return k * 3 + j; };
  Quads quads;
  for (uint32_t k = 0; k < 2; ++k)
    for (uint32_t j = 0; j < 2; ++j)
      quads.push_back({at(k, j), at(k + 1, j), at(k + 1, j + 1), at(k, j + 1)});
  const seat::TriangulatedIntersections hits = seat::find_triangulated_intersections(v, quads);
  assert_int_equal(hits.faces, 0);
  assert_int_equal(hits.triangle_pairs, 0);
}

// A planar square and a convex, non-planar quad above it: split along
// b0-b2 (the split the library's surface queries and many hosts use) it
// stays above the square; split along b1-b3 its low diagonal dips through
// the square. Only a test of both splits calls the pair invalid.
void test_only_the_other_diagonal_intersects(void** state) {
  (void)state;
  const std::vector<Vector3d> v = {{0, 0, 0},        {1, 0, 0},         {1, 1, 0},
                                   {0, 1, 0},        {0.5, -0.3, 0.26}, {1.3, 0.5, -0.02},
                                   {0.5, 1.3, 0.26}, {-0.4, 0.5, -0.02}};
  const Quads quads = {{0, 1, 2, 3}, {4, 5, 6, 7}};
  // One split each (abc, acd): no triangle pair meets.
  auto triangle = [&](uint32_t a, uint32_t b, uint32_t c) {
    seat::IndexedTriangle t;
    t.ids = {a, b, c};
    t.p = {v[a], v[b], v[c]};
    return t;
  };
  for (const auto& s : {triangle(0, 1, 2), triangle(0, 2, 3)}) {
    assert_false(seat::triangles_meet_exact(s, triangle(4, 5, 6)));
    assert_false(seat::triangles_meet_exact(s, triangle(4, 6, 7)));
  }
  const seat::TriangulatedIntersections hits = seat::find_triangulated_intersections(v, quads);
  assert_int_equal(hits.faces, 2);
  assert_int_equal(hits.face_pairs, 1);
  assert_true(hits.triangle_pairs > 0);
  assert_true(seat::quad_planarity(v[4], v[5], v[6], v[7]) > 0.1);
  assert_true(seat::quad_planarity(v[0], v[1], v[2], v[3]) == 0.0);
}

// Faces that share a vertex may meet only there: a quad hinged at the
// square's corner and folded down through it intersects it.
void test_faces_sharing_a_vertex_are_tested(void** state) {
  (void)state;
  const std::vector<Vector3d> v = {{0, 0, 0},       {1, 0, 0},        {1, 1, 0},       {0, 1, 0},
                                   {0.4, 0.3, 0.3}, {0.3, 0.3, -0.3}, {0.3, 0.4, -0.3}};
  // (2, 4, 5, 6): from the corner (1, 1) back over the square, through it.
  const Quads crossing = {{0, 1, 2, 3}, {2, 4, 5, 6}};
  assert_int_equal(seat::find_triangulated_intersections(v, crossing).faces, 2);
  // Hinged at the corner but folded away from the square: only the corner.
  const std::vector<Vector3d> w = {{0, 0, 0},     {1, 0, 0},    {1, 1, 0},    {0, 1, 0},
                                   {2, 1.2, 0.3}, {2, 2, -0.3}, {1.2, 2, 0.3}};
  const Quads away = {{0, 1, 2, 3}, {2, 4, 5, 6}};
  assert_int_equal(seat::find_triangulated_intersections(w, away).faces, 0);
}

}  // namespace

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_orientation_is_exact),
      cmocka_unit_test(test_three_on_an_axis_line),
      cmocka_unit_test(test_flat_grid_is_valid),
      cmocka_unit_test(test_only_the_other_diagonal_intersects),
      cmocka_unit_test(test_faces_sharing_a_vertex_are_tested),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
