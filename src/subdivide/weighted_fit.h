// The weighted fitting (thesis 3.2, 6.2.6; docs/subdivide.md, "The fit"):
// the free control vertices move so the limit surface meets the body where
// the importance map wants support, alternating closest-point updates with
// sparse least-squares solves for a fixed number of iterations.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "subdivide/cage_system.h"
#include "subdivide/control_cage.h"
#include "subdivide/subdivide_settings.h"
#include "subdivide/surface_sampler.h"

namespace seat {

// What the fit reads of the body: per vertex, all of the same length.
struct FitBody {
  const std::vector<Eigen::Vector3d>* positions = nullptr;
  const std::vector<Eigen::Vector3d>* normals = nullptr;  // unit, outward
  const std::vector<double>* importance = nullptr;        // what the fit weighs by
  const std::vector<double>* area = nullptr;              // m^2
};

// Multipliers a refit raises where the last fit broke the surface: per cage
// vertex on the thin-plate term, per body vertex on the penetration penalty,
// per surface sample on the floor's. Empty means 1 everywhere.
struct FitScales {
  std::vector<double> smoothing;
  std::vector<double> penetration;
  std::vector<double> floor;
};

// Behind the surface by more than this (metres) a body vertex's terms fade
// out (docs/subdivide.md, "Terms": taken to be outside the seat's solid).
constexpr double kTermsReach = 0.04;

// The floor's term holds each surface sample this far (metres) above the
// floor rectangle (docs/subdivide.md, "Terms").
constexpr double kFloorMargin = 0.001;

struct CageFit {
  std::vector<Eigen::Vector3d> vertices;  // the cage, moved
  uint32_t iterations = 0;
  // sqrt of the importance-weighted mean squared distance of the loaded body
  // vertices to the surface, at the start and after the last solve (metres)
  double distance_before = 0, distance_after = 0;
  bool cancelled = false;
  bool solver_failed = false;
};

// Fits the cage, from its own vertices (the thin plate's reference) or from
// `start` (a refit resumes from the fit before it), for `iterations`
// closest-point updates. system: made for this cage and sampler (its
// pattern is analysed once, whatever the weights).
CageFit fit_cage(const ControlCage& cage, const SurfaceSampler& sampler, CageSystem& system,
                 const FitBody& body, const SubdivideSettings& settings, const FitScales& scales,
                 const std::vector<Eigen::Vector3d>* start, uint32_t iterations);

}  // namespace seat
