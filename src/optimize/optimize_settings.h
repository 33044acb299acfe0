// The mesh optimisation's controls (thesis 5.4.1 "Error metric
// factors", 5.5 and 7.2.1): the global smoothing and data factors, one factor
// per error metric, the constraint limits and the solver's budget.
// validate_optimize_settings() is the one place they are checked; it throws
// seat::Error naming the field. docs/optimize.md gives the source of every
// default.
#pragma once

#include <cstdint>
#include <functional>

#include "core/progress.h"

namespace seat {

constexpr double kDefaultSmoothingFactor = 1.0;         // lambda_S, thesis 7.2.1 "Smoothing = 1"
constexpr double kDefaultDataFactor = 5.0;              // lambda_D, thesis 7.2.1 "Data = 5" (or 2)
constexpr double kDefaultLaplacianFactor = 10.0;        // lambda_S^l, 1/m^2
constexpr double kDefaultRegularAngleFactor = 1.0;      // lambda_S^A1, 1/rad^2
constexpr double kDefaultMaxAngleFactor = 0.1;          // lambda_S^A2, 1/rad^2
constexpr double kDefaultVertexDistanceFactor = 1e3;    // lambda_D^V, 1/m^2
constexpr double kDefaultPlaneDistanceFactor = 1e3;     // lambda_D^P, 1/m^2
constexpr double kDefaultOptimizeMinEdgeLength = 0.01;  // m, as the fit's min_edge_length
constexpr double kDefaultMinBaseHeight = 0.0;           // m above SeatGrid::floor_z
constexpr uint32_t kDefaultOptimizeIterations = 15;

struct OptimizeSettings {
  double f_s = kDefaultSmoothingFactor;                    // lambda_S, eq. 5.1
  double f_d = kDefaultDataFactor;                         // lambda_D, eq. 5.1
  double laplacian = kDefaultLaplacianFactor;              // eq. 5.2
  double regular_angle = kDefaultRegularAngleFactor;       // eq. 5.3, first part
  double max_angle = kDefaultMaxAngleFactor;               // eq. 5.3, second part
  double vertex_distance = kDefaultVertexDistanceFactor;   // eq. 5.4
  double plane_distance = kDefaultPlaneDistanceFactor;     // eq. 5.5
  double min_edge_length = kDefaultOptimizeMinEdgeLength;  // m, 5.5
  // The base may sink no lower than floor_z + min_base_height (5.5); its top
  // is the lowest point of the rest of the surface.
  double min_base_height = kDefaultMinBaseHeight;
  uint32_t max_iterations = kDefaultOptimizeIterations;
  // D_P measures from planes parallel to the fitted ones through each
  // vertex's start (true), or from the fitted planes themselves as eq. 5.5
  // writes it (false). The fit's repair moves faces off their planes to keep
  // them out of the body; pulling them back onto the planes cuts into it.
  bool plane_distance_from_start = true;
  // Ceres's automatic differentiation instead of the derivatives of 5.7
  // written out; both give the same numbers, the written-out ones faster
  // (docs/optimize.md).
  bool automatic_derivatives = false;
  // Called before the solve and after every iteration with the fraction of
  // the iteration budget spent; returning false cancels the solve.
  std::function<bool(double fraction)> progress;
  // Cancel points outside the solve, where an exception may pass: the
  // validity test before it (docs/cancel.md). Optional.
  const Progress* cancel = nullptr;
};

// Throws SEAT_ERR_INVALID_ARGUMENT for a negative, NaN or infinite factor or
// limit, and for a zero iteration budget.
void validate_optimize_settings(const OptimizeSettings& settings);

}  // namespace seat
