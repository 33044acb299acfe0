// What the skeleton says about the template's rows (thesis 4.3.1-4.3.2;
// Algorithm 6.1, getBodyPartDirections): the roles each row supports, the way
// it runs from the feet towards the head, the body's lateral axis, the side
// the seat pushes from, and a row's frame on its fitted plane.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "body/posed_body.h"
#include "fit/plane_geometry.h"

namespace seat {

// A fitted row's frame on its plane (figure 4.7): up along the body part,
// side towards the person's right, the extent of its relevant vertices and
// the offsets of its four column lines along side.
struct RowFrame {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // c^R
  Eigen::Vector3d up = Eigen::Vector3d::UnitX(), side = Eigen::Vector3d::UnitY();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double lo = 0, hi = 0;  // extent along up from centre
  double width = 0;       // w, along side
};

// The roles each template row supports (thesis 4.3.1, figure 4.5).
uint32_t row_roles(int row, int side);  // side: -1 left, +1 right, 0 both

// The direction row runs in (side -1 left leg, +1 right leg, 0 both or the
// trunk): against the leg bones, along the spine.
Eigen::Vector3d row_direction(const PosedBody& body, int row, int side);

// The body's left-to-right axis: through the hips low down, the shoulders high up.
Eigen::Vector3d lateral_axis(const PosedBody& body, int row);

// The direction the seat pushes a part from: the row's direction crossed with
// the lateral axis, which is the face normal the grid's orientation implies
// (up from under the thighs, forwards from behind the back).
Eigen::Vector3d support_normal(const PosedBody& body, int row, int side);

// The frame of a row on plane, over the given points.
RowFrame make_frame(const Plane& plane, const Eigen::Vector3d& direction,
                    const std::vector<Eigen::Vector3d>& points);

}  // namespace seat
