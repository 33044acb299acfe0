// The per-vertex and per-face weights of the mesh optimisation (thesis 5.4.1),
// read off the face kinds and the grid's topology. docs/optimize.md lists the
// numbers and why.
#pragma once

#include <vector>

#include "grid/seat_grid.h"

namespace seat {

// A vertex's importance is kMinimalImportance plus kPrimaryImportance for
// every supporting (or armrest) face it belongs to: an inner vertex of the
// seat, shared by four such faces, weighs most.
constexpr double kMinimalImportance = 0.03;
constexpr double kPrimaryImportance = 1.0;
// Laplacian neighbour weight of a vertex on the grid's outer loop (the floor
// rectangle when there is a ground ring); 1 elsewhere.
constexpr double kOuterLoopLaplacianWeight = 0.01;
// Regular-angle weight of the outermost ring of faces; 1 inside, 0 on the
// four corner faces, which cannot be planar.
constexpr double kOuterRingRegularWeight = 3.0;

struct EnergyWeights {
  std::vector<double> importance;     // w_i of eq. 5.4 and 5.5, per vertex
  std::vector<double> laplacian;      // w_j of eq. 5.2, per vertex
  std::vector<double> regular_angle;  // w_j^1 of eq. 5.3, per face
  std::vector<double> max_angle;      // w_j^2 of eq. 5.3, per face
  std::vector<double> planarity;      // 1 on a SEAT_FACE_SUPPORT face, 0 elsewhere
};

EnergyWeights energy_weights(const SeatGrid& grid);

}  // namespace seat
