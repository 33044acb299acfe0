// The mesh optimisation as a Ceres problem (thesis 5.2-5.6): the energy of
// eq. 5.1 over the variables of GridParameters, plus the penalties that hold
// what the parameterisation cannot (the minimal edge length and the base's
// top, 5.5). The grid must already be checked (finite, consistent sizes).
#pragma once

#include <memory>
#include <vector>

#include "grid/seat_grid.h"
#include "optimize/energy_terms.h"
#include "optimize/energy_weights.h"
#include "optimize/grid_parameters.h"
#include "optimize/optimize_settings.h"

namespace ceres {
class Problem;
class CostFunction;
}  // namespace ceres

namespace seat {

// Penalty stiffness per unit of (f_s + f_d), 1/m^2: at the defaults a
// millimetre past a limit costs as much as an inner supporting vertex moved by
// 1.7 cm. Stiffer made Levenberg-Marquardt reject most steps that touch a
// limit (docs/optimize.md).
constexpr double kPenaltyStiffness = 1e6;
// The edge penalty starts this much above min_edge_length, so that a solve
// ending on the penalty's slope still clears the limit.
constexpr double kEdgeMargin = 0.05;
// Vertices starting more than this above the base (m) get no base-height
// penalty: no solve moves them that far.
constexpr double kBaseReach = 0.1;
// The base's minimum penalty is this many times stiffer than the others.
constexpr double kFloorStiffening = 10.0;
// Below this much room (m) between its minimum and the lowest point of the
// rest the base's height is held constant.
constexpr double kBaseRoom = 1e-9;

class GridProblem {
 public:
  GridProblem(const SeatGrid& grid, const OptimizeSettings& settings, Derivatives derivatives);
  ~GridProblem();
  GridProblem(const GridProblem&) = delete;
  GridProblem& operator=(const GridProblem&) = delete;

  ceres::Problem& problem() { return *problem_; }
  GridParameters& parameters() { return parameters_; }
  const GridParameters& parameters() const { return parameters_; }

  // The sum of squared residuals at the current values (eq. 5.1 plus the
  // penalties) and, when asked, its gradient by every entry of values().
  double energy(std::vector<double>* gradient = nullptr) const;
  // The input grid with the vertices at the current values.
  SeatGrid grid() const;

 private:
  struct Term {
    ceres::CostFunction* cost;  // owned by problem_
    std::vector<int> blocks;
  };
  void add_term(std::unique_ptr<ceres::CostFunction> cost, const std::vector<uint32_t>& vertices);
  void add_energy(const OptimizeSettings& s);
  void add_penalties(const OptimizeSettings& s);

  SeatGrid grid_;
  EnergyWeights weights_;
  Derivatives derivatives_;
  GridParameters parameters_;
  std::unique_ptr<ceres::Problem> problem_;
  std::vector<Term> terms_;
};

}  // namespace seat
