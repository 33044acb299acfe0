// The generic rectangular control mesh of the thesis's comparison (7.2.4;
// docs/subdivide.md, "Generic patch comparison"): what the weighted fitting
// starts from instead of the template's cage when a host asks for it, to
// show what the template is worth.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "subdivide/control_cage.h"

namespace seat {

// A flat rows x cols grid on the plane that leans against the body from
// behind and below: parallel to the left-right axis and to the diagonal of
// the body's side-view bounding box (front-bottom to back-top), moved back
// until it touches the body and cuts it nowhere. It spans the body's width
// and, along the diagonal, the body from the feet (no lower than
// floor_clear) to the top. No vertex is locked; floor_z (or -infinity) is
// the floor the surface must stay above, as the template's cage's.
// template_grid gives the structure bits and the floor.
ControlCage make_generic_cage(uint32_t rows, uint32_t cols, const SeatGrid& template_grid,
                              const std::vector<Eigen::Vector3d>& body, double floor_z,
                              double floor_clear);

}  // namespace seat
