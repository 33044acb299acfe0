// The template model's params checked and resolved (docs/validation.md; defaults in
// docs/template.md).
#include "fit/fit_settings.h"

#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "core/numeric.h"
#include "core/param_checks.h"

namespace seat {
namespace {

constexpr uint32_t kKnownFlags = SEAT_GENERATE_NO_ARMRESTS | SEAT_GENERATE_NO_BORDER |
                                 SEAT_GENERATE_NO_SPECIAL_CASES | SEAT_GENERATE_HEADREST |
                                 SEAT_GENERATE_FLOOR_HEIGHT | SEAT_GENERATE_ALLOW_INVALID |
                                 SEAT_GENERATE_NO_OPTIMIZE | SEAT_GENERATE_NO_WEIGHTED_FITTING |
                                 SEAT_GENERATE_GRID_CAGE | SEAT_GENERATE_GENERIC_PATCH;

// A length field in body units, 0 = the default in metres; returns metres.
double resolve_length(const char* field, double value, double default_m, const PosedBody& body) {
  const Frame& f = body.frame;
  check_finite_value(field, value);
  if (value == 0) return default_m;
  check_range(field, value, 0.0, f.length_out(body.stats.size), true);
  return value / f.units_per_metre();
}

double resolve_angle(const char* field, double value, double default_deg) {
  return radians(resolve_in_range(field, value, default_deg, 0.0, 180.0, true, false));
}

void resolve_softness(const seat_generate_params_t& p, const PosedBody& body, FitSettings& s) {
  char field[32];
  for (int r = 0; r < SEAT_ROLE_CAPACITY; ++r) {
    std::snprintf(field, sizeof field, "softness[%d]", r);
    const double t = p.softness[r];
    check_finite_value(field, t);
    if (r >= SEAT_ROLE_COUNT) {
      if (t != 0) {
        fail(SEAT_ERR_INVALID_ARGUMENT, "%s is %g but role %d does not exist; it must be 0", field,
             t, r);
      }
      continue;
    }
    if (t == 0) {
      s.role_softness[r] = default_softness(r);
      continue;
    }
    check_range(field, t, 0.0, body.frame.length_out(body.stats.size), true);
    s.role_softness[r] = t / body.frame.units_per_metre();
  }
}

// The floor's internal z: the caller gives a height along its up axis.
double resolve_floor(const seat_generate_params_t& p, const PosedBody& body) {
  if (!(p.flags & SEAT_GENERATE_FLOOR_HEIGHT)) return body.stats.bbox_min.z();
  check_finite_value("floor_height", p.floor_height);
  // Up is a signed axis: the frame maps it onto +Z exactly, and a caller's
  // height is taken from the body's origin as its points are.
  const double z = body.frame.height_in(p.floor_height);
  if (z > body.stats.bbox_min.z() + 1e-9) {
    fail(SEAT_ERR_OUT_OF_RANGE, "floor_height %g is above the body's lowest point %g (body units)",
         p.floor_height, body.frame.height_out(body.stats.bbox_min.z()));
  }
  if (z < body.stats.bbox_min.z() - body.stats.size) {
    fail(SEAT_ERR_OUT_OF_RANGE,
         "floor_height %g is more than the body's size below its lowest point", p.floor_height);
  }
  return z;
}

}  // namespace

double default_softness(int32_t role) {
  switch (role) {
    case SEAT_ROLE_PELVIS:
    case SEAT_ROLE_THIGH_L:
    case SEAT_ROLE_THIGH_R:
      return 0.03;
    case SEAT_ROLE_SPINE_LOWER:
    case SEAT_ROLE_SPINE_MIDDLE:
    case SEAT_ROLE_SPINE_UPPER:
    case SEAT_ROLE_SHIN_L:
    case SEAT_ROLE_SHIN_R:
      return 0.02;
    default:
      return 0.01;
  }
}

FitSettings validate_generate_params(const seat_generate_params_t& p, const PosedBody& body) {
  FitSettings s;
  if (p.flags & ~kKnownFlags) {
    fail(SEAT_ERR_INVALID_ARGUMENT,
         "seat_generate_params_t.flags 0x%x has bits this version does not know", p.flags);
  }
  if (p.model > SEAT_MODEL_INITIAL) {
    fail(SEAT_ERR_INVALID_ARGUMENT, "model %u is not a SEAT_MODEL_* value", p.model);
  }
  s.model = p.model;
  s.armrests = !(p.flags & SEAT_GENERATE_NO_ARMRESTS);
  // The rings are the advanced model's refinement (thesis 4.3.4); the
  // initial model's strip stands on its own (figure 4.3), and rings round a
  // one-column strip folded at every row cut into the body.
  s.border = !(p.flags & SEAT_GENERATE_NO_BORDER) && s.model != SEAT_MODEL_INITIAL;
  s.special_cases = !(p.flags & SEAT_GENERATE_NO_SPECIAL_CASES);
  s.headrest = (p.flags & SEAT_GENERATE_HEADREST) != 0;
  s.allow_invalid = (p.flags & SEAT_GENERATE_ALLOW_INVALID) != 0;
  s.optimize = !(p.flags & SEAT_GENERATE_NO_OPTIMIZE);
  if (s.headrest && s.model != SEAT_MODEL_INITIAL) {
    fail(SEAT_ERR_INVALID_ARGUMENT, "SEAT_GENERATE_HEADREST needs model SEAT_MODEL_INITIAL");
  }
  s.seed = p.seed;
  if (p.ransac_iterations != 0) {
    if (p.ransac_iterations > 100000) {
      fail(SEAT_ERR_OUT_OF_RANGE, "ransac_iterations %u is outside [1, 100000]",
           p.ransac_iterations);
    }
    s.ransac_iterations = p.ransac_iterations;
  }
  s.supporting_distance = resolve_length("supporting_distance", p.supporting_distance,
                                         kDefaultSupportingDistance, body);
  resolve_softness(p, body, s);
  s.skin_threshold = resolve_in_range("skin_threshold", p.skin_threshold, kDefaultSkinThreshold,
                                      0.0, 1.0, true, false);
  s.importance_threshold = resolve_in_range("importance_threshold", p.importance_threshold,
                                            kDefaultImportanceThreshold, 0.0, 1.0, false, true);
  s.reference_penalty =
      resolve_in_range("reference_penalty", p.reference_penalty, 1.0, 0.0, 1.0, false, false);
  s.angle_penalty = resolve_in_range("angle_penalty", p.angle_penalty, 1.0, 0.0, 1.0, false, false);
  s.reference_angle =
      resolve_angle("reference_angle_deg", p.reference_angle_deg, kDefaultReferenceAngleDeg);
  s.parent_angle = resolve_angle("parent_angle_deg", p.parent_angle_deg, kDefaultParentAngleDeg);
  s.inner_width_fraction = resolve_in_range("inner_width_fraction", p.inner_width_fraction,
                                            kDefaultInnerWidthFraction, 0.0, 0.5, true, true);
  s.border_width = resolve_length("border_width", p.border_width, kDefaultBorderWidth, body);
  s.crossed_legs_distance = resolve_length("crossed_legs_distance", p.crossed_legs_distance,
                                           kDefaultCrossedLegsDistance, body);
  s.back_row_share = resolve_in_range("back_row_share", p.back_row_share, kDefaultBackRowShare, 0.0,
                                      1.0, false, true);
  s.min_edge_length =
      resolve_length("min_edge_length", p.min_edge_length, kDefaultMinEdgeLength, body);
  s.floor_z = resolve_floor(p, body);
  return s;
}

std::vector<double> vertex_softness(const PosedBody& body, const FitSettings& s) {
  const size_t n = body.positions.size();
  std::vector<double> out(n, 0.0);
  for (size_t v = 0; v < n; ++v) {
    double t = 0;
    for (uint64_t i = body.influence_begin[v]; i < body.influence_begin[v + 1]; ++i) {
      const Influence& in = body.influences[i];
      const int32_t role = body.joints[in.joint].role;
      const double soft = role > 0 && role < SEAT_ROLE_COUNT ? s.role_softness[role]
                                                             : default_softness(SEAT_ROLE_OTHER);
      t += in.weight * soft;
    }
    out[v] = t;
  }
  return out;
}

}  // namespace seat
