// Units and axes: the caller's frame to the internal one and back (docs/frames.md).
#include "core/frame.h"

#include <Eigen/Geometry>
#include <cmath>

#include "core/error.h"
#include "seat.h"

namespace seat {

Eigen::Vector3d axis_vector(int32_t axis) {
  switch (axis) {
    case SEAT_AXIS_POS_X:
      return Eigen::Vector3d::UnitX();
    case SEAT_AXIS_NEG_X:
      return -Eigen::Vector3d::UnitX();
    case SEAT_AXIS_POS_Y:
      return Eigen::Vector3d::UnitY();
    case SEAT_AXIS_NEG_Y:
      return -Eigen::Vector3d::UnitY();
    case SEAT_AXIS_POS_Z:
      return Eigen::Vector3d::UnitZ();
    default:
      return -Eigen::Vector3d::UnitZ();
  }
}

// A signed axis picks one coordinate exactly: no products, no rounding.
double Frame::axis_vector_dot(int32_t axis, const Eigen::Vector3d& p) {
  const int k = (axis - 1) / 2;
  return axis % 2 == 1 ? p[k] : -p[k];
}

const char* axis_name(int32_t axis) {
  static const char* const names[] = {"default", "+X", "-X", "+Y", "-Y", "+Z", "-Z"};
  return axis >= 0 && axis <= SEAT_AXIS_NEG_Z ? names[axis] : "?";
}

Frame::Frame(int32_t up_axis, int32_t forward_axis, double units_per_metre)
    : up_(up_axis == SEAT_AXIS_DEFAULT ? SEAT_AXIS_POS_Z : up_axis),
      forward_(forward_axis == SEAT_AXIS_DEFAULT ? SEAT_AXIS_NEG_X : forward_axis),
      units_per_metre_(units_per_metre == 0.0 ? 1.0 : units_per_metre) {
  const Eigen::Vector3d up = axis_vector(up_);
  const Eigen::Vector3d forward = axis_vector(forward_);
  // Internal X points backwards, Z up, and Y = Z x X completes a right-handed
  // frame, so the person's left (up x forward) is internal -Y.
  const Eigen::Vector3d x = -forward;
  const Eigen::Vector3d y = up.cross(x);
  to_internal_.row(0) = x.transpose();
  to_internal_.row(1) = y.transpose();
  to_internal_.row(2) = up.transpose();
}

Frame make_frame(int32_t up_axis, int32_t forward_axis, double units_per_metre) {
  if (up_axis < SEAT_AXIS_DEFAULT || up_axis > SEAT_AXIS_NEG_Z) {
    fail(SEAT_ERR_INVALID_ARGUMENT, "up_axis %d is not a SEAT_AXIS_* value", up_axis);
  }
  if (forward_axis < SEAT_AXIS_DEFAULT || forward_axis > SEAT_AXIS_NEG_Z) {
    fail(SEAT_ERR_INVALID_ARGUMENT, "forward_axis %d is not a SEAT_AXIS_* value", forward_axis);
  }
  // The bounds keep every read-out finite and normal: a body's volume goes out
  // in units^3, and 1e300 units per metre would report it as infinity.
  constexpr double kFewestUnits = 1e-6, kMostUnits = 1e9;
  if (!std::isfinite(units_per_metre) || units_per_metre < 0.0) {
    fail(SEAT_ERR_INVALID_ARGUMENT, "units_per_metre %g must be finite and positive (0 = metres)",
         units_per_metre);
  }
  if (units_per_metre != 0.0 && (units_per_metre < kFewestUnits || units_per_metre > kMostUnits)) {
    fail(SEAT_ERR_INVALID_ARGUMENT, "units_per_metre %g is outside 1e-06-1e+09 (0 = metres)",
         units_per_metre);
  }
  Frame frame(up_axis, forward_axis, units_per_metre);
  const Eigen::Vector3d up = axis_vector(frame.up_axis());
  const Eigen::Vector3d forward = axis_vector(frame.forward_axis());
  if (up.dot(forward) != 0.0) {
    fail(SEAT_ERR_INVALID_ARGUMENT, "forward_axis %s is not perpendicular to up_axis %s",
         axis_name(frame.forward_axis()), axis_name(frame.up_axis()));
  }
  return frame;
}

}  // namespace seat
