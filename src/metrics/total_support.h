// Total support TS (thesis 7.1.1; docs/metrics.md, "Total support"): the
// importance of the body vertices that lie within the supporting distance of
// a face's plane and inside the face, each counted once, with the shares of
// the importance map's support force they carry.
#pragma once

#include <cstdint>
#include <vector>

#include "body/posed_body.h"
#include "core/progress.h"
#include "grid/seat_grid.h"
#include "importance/importance_map.h"

namespace seat {

struct SupportMeasure {
  std::vector<uint8_t> supported;  // per body vertex
  uint64_t supported_vertices = 0;
  double total_support = 0;
  double total_importance = 0;
  double supported_weight_share = 0;
  double supported_force_share = 0;
};

// What a caller already knows, each optional (per body vertex):
// distance_lower_bound, a lower bound on its distance to the grid's
// triangulated surface (both triangles of every face taking part), so a
// vertex too far from every face to be supported is not tested;
// closest_triangle (2 f or 2 f + 1 for face f, or kNoTriangle), whose face is
// tried first: the one that supports it, nearly always; supported_elsewhere,
// vertices other faces support (the faces outside the grid), which count as
// supported here too, once.
struct SupportHints {
  const std::vector<double>* distance_lower_bound = nullptr;
  const std::vector<uint32_t>* closest_triangle = nullptr;
  const std::vector<uint8_t>* supported_elsewhere = nullptr;
};

// softness: per body vertex (t^s, metres); importance and force may be empty
// (they then count as zero); weight: M g in newtons.
SupportMeasure measure_total_support(const PosedBody& body, const std::vector<double>& importance,
                                     const std::vector<Eigen::Vector3d>& force, double weight,
                                     const SeatGrid& grid, double supporting_distance,
                                     const std::vector<double>& softness, const Progress& progress,
                                     const SupportHints& hints = SupportHints{});

}  // namespace seat
