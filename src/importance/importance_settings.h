// The importance map's controls (docs/importance.md) resolved from
// seat_importance_params_t: defaults filled in, every field checked against
// the body it will be applied to. validate_importance_params() is the one
// place these params are checked; it throws seat::Error naming the field.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "body/posed_body.h"
#include "seat.h"

namespace seat {

// Defaults (docs/importance.md says why each).
constexpr int kDefaultFrictionEdges = 8;
constexpr double kDefaultFrictionMu = 0.5;
constexpr double kDefaultSupportConeDeg = 100.0;
constexpr double kDefaultFloorBandMetres = 0.02;
constexpr uint32_t kDefaultMaxIterations = 100;
constexpr double kDefaultStiffness = 2.5e5;  // N/m^3, docs/metrics.md, "Elastic bed"

struct ImportanceSettings {
  uint32_t supported_roles = SEAT_IMPORTANCE_DEFAULT_ROLES;
  bool frictionless = false;
  int friction_edges = kDefaultFrictionEdges;
  double friction_mu = kDefaultFrictionMu;
  double support_cone_cos = 0;  // cos(support_cone_deg)
  bool floor = false;
  bool front_support = false;                   // may the support push the person backwards?
  bool through_body = false;                    // may it push where the body covers itself?
  double floor_band = kDefaultFloorBandMetres;  // metres
  uint32_t max_iterations = kDefaultMaxIterations;
  std::array<double, SEAT_ROLE_COUNT> stiffness{};  // N/m^3, 0 for unsupported roles
  std::vector<double> host_importance;              // empty: the fitting uses the pressure
};

// The shim has already gated struct_size, flags and reserved bytes.
ImportanceSettings validate_importance_params(const seat_importance_params_t& params,
                                              const PosedBody& body);

}  // namespace seat
