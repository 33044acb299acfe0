// Caller rotations (quaternions or matrices) checked and conjugated into the internal frame
// (docs/frames.md).
#include "body/rotation_input.h"

#include <Eigen/Geometry>
#include <cinttypes>

#include "core/error.h"

namespace seat {
namespace {

Eigen::Matrix3d row_rotation(const ArrayView& v, uint64_t r) {
  if (v.components == 4) {
    const Eigen::Vector4d q(v.f64(r, 0), v.f64(r, 1), v.f64(r, 2), v.f64(r, 3));
    if (!(q.norm() > 1e-9)) {
      fail(SEAT_ERR_OUT_OF_RANGE, "%s[%" PRIu64 "] is not a unit quaternion (length %g)", v.name, r,
           q.norm());
    }
    return Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
  }
  Eigen::Matrix3d m;
  for (int i = 0; i < 9; ++i) m(i / 3, i % 3) = v.f64(r, i);
  // Tolerant enough for matrices printed with 6 decimals.
  const double orthogonality =
      (m.transpose() * m - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthogonality > 1e-4 || m.determinant() <= 0) {
    fail(SEAT_ERR_OUT_OF_RANGE,
         "%s[%" PRIu64 "] is not a rotation matrix (|R^T R - I| = %g, det = %g)", v.name, r,
         orthogonality, m.determinant());
  }
  return m;
}

}  // namespace

std::vector<Eigen::Matrix3d> read_rotations(ArrayView view, uint64_t rows, const Frame& frame) {
  if (view.components != 4 && view.components != 9) {
    fail(SEAT_ERR_BAD_ARRAY_TYPE, "%s.components is %d; it must be 4 (quaternion) or 9 (matrix)",
         view.name, view.components);
  }
  check_layout(view, {kFloatTypes, 4, 9, rows, rows});
  check_finite(view);
  Eigen::Matrix3d to_internal;
  for (int c = 0; c < 3; ++c) to_internal.col(c) = frame.direction_in(Eigen::Vector3d::Unit(c));
  std::vector<Eigen::Matrix3d> out;
  for (uint64_t r = 0; r < view.count; ++r) {
    out.push_back(to_internal * row_rotation(view, r) * to_internal.transpose());
  }
  return out;
}

}  // namespace seat
