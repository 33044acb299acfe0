// The caller's frame (units and axes) and the conversion to and from the
// library's internal frame: metres, right-handed, Z up, the person facing -X,
// the person's left at -Y (docs/frames.md explains why this differs from the
// thesis, 4.2.1). Axes are signed coordinate axes, so the rotation is a signed
// permutation and converts exactly; only the unit scale rounds. Points are
// taken relative to an origin on the body (docs/frames.md, "Precision"), so
// the library works with the same digits wherever the body lies.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace seat {

class Frame {
 public:
  // up and forward are SEAT_AXIS_* values, already checked by make_frame.
  Frame(int32_t up_axis, int32_t forward_axis, double units_per_metre);
  Frame() : Frame(0, 0, 1.0) {}

  Eigen::Vector3d point_in(const Eigen::Vector3d& caller) const {
    return to_internal_ * (caller - origin_) / units_per_metre_;
  }
  // A difference of two points (a translation): no origin.
  Eigen::Vector3d displacement_in(const Eigen::Vector3d& caller) const {
    return to_internal_ * caller / units_per_metre_;
  }
  Eigen::Vector3d direction_in(const Eigen::Vector3d& caller) const {
    return to_internal_ * caller;
  }
  Eigen::Vector3d point_out(const Eigen::Vector3d& internal) const {
    return to_internal_.transpose() * internal * units_per_metre_ + origin_;
  }
  // A height along the caller's up axis and the internal z of that level.
  double height_in(double caller) const {
    return (caller - axis_vector_dot(up_, origin_)) / units_per_metre_;
  }
  double height_out(double z) const { return z * units_per_metre_ + axis_vector_dot(up_, origin_); }
  Eigen::Vector3d direction_out(const Eigen::Vector3d& internal) const {
    return to_internal_.transpose() * internal;
  }
  double length_out(double metres) const { return metres * units_per_metre_; }
  double units_per_metre() const { return units_per_metre_; }
  int32_t up_axis() const { return up_; }
  int32_t forward_axis() const { return forward_; }
  // The caller's point that becomes the internal origin (caller units).
  void set_origin(const Eigen::Vector3d& caller) { origin_ = caller; }
  // This frame, for a body built in `inner`'s internal coordinates (the
  // manikin's, a posed body's) that validation then re-based on its own
  // origin: the caller's point of that origin becomes this frame's.
  Frame with_origin_of(const Frame& inner) const {
    Frame f = *this;
    f.origin_ = point_out(inner.origin());
    return f;
  }
  const Eigen::Vector3d& origin() const { return origin_; }

 private:
  int32_t up_;
  int32_t forward_;
  double units_per_metre_;
  Eigen::Matrix3d to_internal_;  // rows: internal X, Y, Z in caller axes
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  static double axis_vector_dot(int32_t axis, const Eigen::Vector3d& p);
};

// Unit vector of a SEAT_AXIS_* value (1..6).
Eigen::Vector3d axis_vector(int32_t axis);
// "+Y", "-Z", ...
const char* axis_name(int32_t axis);

// Checks the desc's axis and unit fields (0 = default) and builds the frame.
// Throws seat::Error with SEAT_ERR_INVALID_ARGUMENT.
Frame make_frame(int32_t up_axis, int32_t forward_axis, double units_per_metre);

}  // namespace seat
