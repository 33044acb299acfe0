// The importance map's params checked and resolved (docs/validation.md, docs/importance.md).
#include "importance/importance_settings.h"

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "core/array_view.h"
#include "core/error.h"
#include "core/numeric.h"
#include "core/param_checks.h"

namespace seat {
namespace {

// Far beyond any tissue or cushion (1e3..1e7 N/m^3); the bounds keep the
// weights' ratios and sums inside double range.
constexpr double kMinStiffness = 1e-6;
constexpr double kMaxStiffness = 1e12;
// The host's importance: any scale, since only its ratios matter (the fit
// weighs by them exactly: fit/fit_inputs.h), up to where its sum over the
// most vertices a body may have, and its square, stay finite.
constexpr double kMaxHostImportance = 1e150;

uint32_t resolve_roles(uint32_t mask) {
  if (mask == 0) return SEAT_IMPORTANCE_DEFAULT_ROLES;
  if (mask == SEAT_ROLES_NONE) return 0;
  for (int bit = SEAT_ROLE_COUNT; bit < 32; ++bit) {
    if (mask & (1u << bit)) {
      fail(SEAT_ERR_INVALID_ARGUMENT,
           "supported_roles bit %d names no role (roles are 0..%d; SEAT_ROLES_NONE "
           "must stand alone)",
           bit, SEAT_ROLE_COUNT - 1);
    }
  }
  return mask;
}

void resolve_stiffness(const seat_importance_params_t& p, ImportanceSettings& s) {
  char field[40];
  for (int r = 0; r < SEAT_ROLE_CAPACITY; ++r) {
    const double k = p.role_stiffness[r];
    std::snprintf(field, sizeof field, "role_stiffness[%d]", r);
    check_finite_value(field, k);
    if (r >= SEAT_ROLE_COUNT) {
      if (k != 0) {
        fail(SEAT_ERR_INVALID_ARGUMENT, "%s is %g but role %d does not exist; it must be 0", field,
             k, r);
      }
      continue;
    }
    if (k != 0 && !(k >= kMinStiffness && k <= kMaxStiffness)) {
      fail(SEAT_ERR_OUT_OF_RANGE, "%s %g is outside [%g, %g] N/m^3", field, k, kMinStiffness,
           kMaxStiffness);
    }
    const double resolved = k == 0 ? kDefaultStiffness : k;
    s.stiffness[r] = (s.supported_roles & (1u << r)) ? resolved : 0.0;
  }
}

void resolve_host_importance(const seat_array_t& array, const PosedBody& body,
                             ImportanceSettings& s) {
  ArrayView view = make_view("importance", array);
  if (!view.given()) return;
  const uint64_t vertices = body.positions.size();
  check_layout(view, ArrayRule{kFloatTypes, 1, 1, 0, UINT64_MAX / 16});
  check_count_matches(view, vertices, "the body's vertices");
  check_finite(view);
  s.host_importance.resize(vertices);
  double sum = 0;
  for (uint64_t i = 0; i < vertices; ++i) {
    const double v = view.f64(i, 0);
    if (v < 0)
      fail(SEAT_ERR_OUT_OF_RANGE, "importance[%llu] %g is negative",
           static_cast<unsigned long long>(i), v);
    if (v > kMaxHostImportance)
      fail(SEAT_ERR_OUT_OF_RANGE,
           "importance[%llu] %g is above %g: only the ratios matter, so scale it down",
           static_cast<unsigned long long>(i), v, kMaxHostImportance);
    s.host_importance[i] = v;
    sum += v;
  }
  if (!(sum > 0)) fail(SEAT_ERR_OUT_OF_RANGE, "importance is 0 at every vertex");
}

}  // namespace

ImportanceSettings validate_importance_params(const seat_importance_params_t& p,
                                              const PosedBody& body) {
  ImportanceSettings s;
  s.supported_roles = resolve_roles(p.supported_roles);
  s.frictionless = (p.flags & SEAT_IMPORTANCE_FRICTIONLESS) != 0;
  s.floor = (p.flags & SEAT_IMPORTANCE_FLOOR) != 0;
  s.front_support = (p.flags & SEAT_IMPORTANCE_FRONT_SUPPORT) != 0;
  s.through_body = (p.flags & SEAT_IMPORTANCE_THROUGH_BODY) != 0;

  if (p.friction_edges != 0) {
    if (p.friction_edges < 3 || p.friction_edges > 64) {
      fail(SEAT_ERR_OUT_OF_RANGE, "friction_edges %u is outside 3..64", p.friction_edges);
    }
    s.friction_edges = static_cast<int>(p.friction_edges);
  }
  if (p.friction_mu != 0) {
    check_range("friction_mu", p.friction_mu, 0.0, 2.0, true);
    s.friction_mu = p.friction_mu;
  }
  double cone_deg = kDefaultSupportConeDeg;
  if (p.support_cone_deg != 0) {
    check_range("support_cone_deg", p.support_cone_deg, 0.0, 180.0, true);
    cone_deg = p.support_cone_deg;
  }
  s.support_cone_cos = std::cos(radians(cone_deg));
  if (p.floor_band != 0) {
    const double metres = p.floor_band / body.frame.units_per_metre();
    check_range("floor_band", p.floor_band, 0.0, body.frame.length_out(body.stats.size), true);
    s.floor_band = metres;
  }
  if (p.max_iterations != 0) {
    if (p.max_iterations > 10000) {
      fail(SEAT_ERR_OUT_OF_RANGE, "max_iterations %u is outside 1..10000", p.max_iterations);
    }
    s.max_iterations = p.max_iterations;
  }
  resolve_stiffness(p, s);
  resolve_host_importance(p.importance, body, s);
  return s;
}

}  // namespace seat
