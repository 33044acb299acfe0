// Penetration (docs/metrics.md, "Penetration"): how deep body vertices lie
// inside the seat's solid beyond their softness.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/progress.h"
#include "geometry/body_proximity.h"
#include "geometry/seat_surface_query.h"

namespace seat {

struct PenetrationMeasure {
  uint64_t penetrating_vertices = 0;  // inside deeper than their softness
  double penetration = 0;             // max(depth - softness) over them, metres
};

// Depth: the distance to the closest seat point, from the proximity where it
// found one, from an unbounded query for the (rare) vertices deeper inside.
// cut (optional, per vertex): marks the penetrating vertices, and those it
// already marks (cut by another surface) are not counted again.
PenetrationMeasure measure_penetration(const std::vector<Eigen::Vector3d>& positions,
                                       const std::vector<double>& softness,
                                       const SeatSurface& surface, const BodyProximity& proximity,
                                       const Progress& progress,
                                       std::vector<uint8_t>* cut = nullptr);

}  // namespace seat
