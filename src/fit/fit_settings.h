// The template model's controls (thesis 4.2-4.3) resolved from seat_generate_params_t:
// defaults filled in, lengths converted to metres, every field checked against
// the body. validate_generate_params() is the one place these params are
// checked; it throws seat::Error naming the field. docs/template.md gives the
// source of every default.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "body/posed_body.h"
#include "seat.h"

namespace seat {

constexpr uint32_t kDefaultRansacIterations = 300;
constexpr double kDefaultSupportingDistance = 0.02;  // m
constexpr double kDefaultSkinThreshold = 0.5;
constexpr double kDefaultImportanceThreshold = 0.01;
constexpr double kDefaultReferenceAngleDeg = 45.0;  // pi/4, eq. 4.7
constexpr double kDefaultParentAngleDeg = 30.0;     // pi/6, eq. 4.8
constexpr double kDefaultInnerWidthFraction = 0.2;
constexpr double kDefaultBorderWidth = 0.13;          // m, Algorithm 6.6
constexpr double kDefaultCrossedLegsDistance = 0.15;  // m, Algorithm 6.4
constexpr double kDefaultBackRowShare = 0.01;
constexpr double kDefaultMinEdgeLength = 0.01;  // m

// How the template is built: the thesis's construction (all false), or the
// changes a step of the fallback ladder makes (docs/template.md, "The
// fallback ladder"; pipeline/fallback_ladder.h).
struct TemplateVariant {
  bool merge_legs = false;  // every leg row one plane under both legs (Algorithm 6.4)
  bool leg_rest = false;    // the shin and feet rows under the legs, the ground ring under the seat
  bool narrow_outer = false;   // outer columns no wider than the body part beside them
  uint32_t skeleton_rows = 0;  // bit per template row: the skeleton's support plane
};

struct FitSettings {
  uint32_t model = SEAT_MODEL_ADVANCED;
  bool armrests = true, border = true, special_cases = true, headrest = false;
  bool allow_invalid = false;
  bool optimize = true;  // run the mesh optimisation after the fit (src/optimize)
  uint64_t seed = 0;
  uint32_t ransac_iterations = kDefaultRansacIterations;
  double supporting_distance = kDefaultSupportingDistance;
  std::array<double, SEAT_ROLE_COUNT> role_softness{};  // m
  double skin_threshold = kDefaultSkinThreshold;
  double importance_threshold = kDefaultImportanceThreshold;
  double reference_penalty = 1.0, angle_penalty = 1.0;
  double reference_angle = 0, parent_angle = 0;  // radians
  double inner_width_fraction = kDefaultInnerWidthFraction;
  double border_width = kDefaultBorderWidth;
  double crossed_legs_distance = kDefaultCrossedLegsDistance;
  double back_row_share = kDefaultBackRowShare;
  double min_edge_length = kDefaultMinEdgeLength;
  double floor_z = 0;  // internal z of the floor, m
  TemplateVariant variant;
};

// The default softness of a role (m): what a cushion and tissue give.
double default_softness(int32_t role);

// The shim has already gated struct_size and the reserved bytes.
FitSettings validate_generate_params(const seat_generate_params_t& params, const PosedBody& body);

// t^s of every body vertex: the roles' softness blended by skinning weight.
std::vector<double> vertex_softness(const PosedBody& body, const FitSettings& settings);

}  // namespace seat
