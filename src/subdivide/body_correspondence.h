// Where each body vertex meets the sampled surface (docs/subdivide.md,
// "Correspondences"): the point of the surface's triangles (each surface
// quad split along its corner 0-2 diagonal, as the metrics split it) whose
// interpolated normal passes through it, found from the quad of its nearest
// sample (a k-d tree over the samples, nanoflann) and then followed from one
// fit iteration to the next from where it was, so a correspondence moves
// continuously with the surface instead of jumping.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "core/progress.h"

namespace seat {

// The sampled surface as the walk reads it: rows x cols quads, row-major
// samples, unit normals towards the body.
struct SampledSurface {
  uint32_t rows = 0, cols = 0;
  const std::vector<Eigen::Vector3d>* positions = nullptr;
  const std::vector<Eigen::Vector3d>* normals = nullptr;
  uint32_t sample(uint32_t i, uint32_t j) const { return i * (cols + 1) + j; }
  // Quad q's triangle h (0: corners 0 1 2, 1: corners 0 2 3), as corner numbers.
  static std::array<int, 3> corners(int h) {
    return h == 0 ? std::array<int, 3>{0, 1, 2} : std::array<int, 3>{0, 2, 3};
  }
  uint32_t corner_sample(uint32_t quad, int k) const;
};

struct Correspondence {
  uint32_t quad = 0;
  uint8_t half = 0;                     // the triangle of the quad
  std::array<double, 3> bary{1, 0, 0};  // over SampledSurface::corners(half)
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // interpolated, unit, towards the body
  double distance = 0;  // signed along the normal side: positive in front (the body's side)
};

// A body vertex and where it meets the surface.
struct Tracked {
  uint32_t vertex = 0;
  Correspondence c;
};

// The points within `radius` of the surface with their correspondences
// (the normal-field projection): the points are bucketed into cells, one
// k-d tree query per cell skips a cell too far for any of its points to be
// within radius, and each point's projection starts at the quad of its own
// nearest sample (a cell's would depend on where the cell boundaries fall).
// cancel (optional): a cancel point per cell.
std::vector<Tracked> track_near(const SampledSurface& surface,
                                const std::vector<Eigen::Vector3d>& points, double radius,
                                const Progress* cancel = nullptr);

// Moves c to where x meets the surface along its interpolated normals (the
// normal-field projection), from c's triangle across neighbouring ones: a
// continuous function of x and the surface where the projection is unique.
void project_correspondence(const SampledSurface& surface, const Eigen::Vector3d& x,
                            Correspondence& c);

}  // namespace seat
