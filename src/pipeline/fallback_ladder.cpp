// The fallback ladder (docs/template.md, "The fallback ladder"): a designer's
// changes to a template seat that cuts into the body or is not valid, tried
// in order on top of each other; the first valid seat is kept.
#include "pipeline/fallback_ladder.h"

#include <algorithm>

#include "fit/pose_screening.h"
#include "grid/triangulated_validity.h"

namespace seat {
namespace {

constexpr uint32_t kArmrestBits = SEAT_STRUCTURE_ARMREST_LEFT | SEAT_STRUCTURE_ARMREST_RIGHT;

// The template rows (SEAT_ROW_*) of the grid faces r, c for which
// offends(f, r, c) holds (f = r * cols + c), a ring face counting for the
// row beside it; every row when no face does.
template <class Offends>
uint32_t template_rows_where(const SeatGrid& g, bool border, Offends offends) {
  const uint32_t fitted = std::max<uint32_t>(g.fitted_rows, 1);
  const int offset = border ? static_cast<int>(g.rows - fitted) / 2 : 0;
  uint32_t rows = 0;
  for (uint32_t r = 0; r < g.rows; ++r) {
    for (uint32_t c = 0; c < g.cols; ++c) {
      if (!offends(size_t{r} * g.cols + c, r, c)) continue;
      const int row = std::clamp(static_cast<int>(r) - offset, 0, static_cast<int>(fitted) - 1);
      rows |= 1u << row;
    }
  }
  return rows != 0 ? rows : (1u << fitted) - 1;
}

// The template rows whose faces, or the ring faces beside them, are cut or
// intersect: the rows the last step rebuilds on the skeleton's planes.
// Every row when none can be told (a non-convex face).
uint32_t offending_rows(const GeneratedSeat& seat, bool border) {
  const SeatMetrics& m = seat.metrics;
  return template_rows_where(seat.grid, border, [&m](size_t f, uint32_t, uint32_t) {
    const bool cut = f < m.face_cuts.per_face.size() && m.face_cuts.per_face[f] > 0;
    return cut || (f < m.intersecting_faces.size() && m.intersecting_faces[f] != 0);
  });
}

// What the armrests of the template's seat became once a step dropped them.
void mark_dropped_armrests(GeneratedSeat& seat, const std::array<uint32_t, 2>& template_codes) {
  for (int side = 0; side < 2; ++side) {
    const uint32_t code = template_codes[side];
    seat.armrests[side] =
        code == SEAT_ARMREST_ACCEPTED ? static_cast<uint32_t>(SEAT_ARMREST_BROKE_SEAT) : code;
  }
}

// One rung: the seat built with `variant` and no armrests, from the fitted
// grid when the variant is the template's own.
void try_step(const PosedBody& body, const ImportanceMap& map, const SeatSettings& s,
              const SeatGrid& fitted, const TemplateVariant& variant, SeatJudge& judge,
              const Progress& progress, GeneratedSeat& out) {
  SeatSettings changed = s;
  changed.fit.variant = variant;
  const bool refit =
      variant.merge_legs || variant.leg_rest || variant.narrow_outer || variant.skeleton_rows != 0;
  const SeatGrid grid = refit ? fit_template(body, map, changed, progress) : fitted;
  finish_seat(body, map, changed, grid, false, judge, progress, out);
}

// How a step of the ladder adds to the variant before it: the step is
// tried, skipped (it does not apply to this seat or body) or the ladder
// ends (the initial model's strip has no leg rows).
enum class StepUse { kTry, kSkip, kEnd };

StepUse add_step(uint32_t step, const PosedBody& body, const SeatSettings& s, bool armrests,
                 uint32_t offending, TemplateVariant& variant) {
  if (step == SEAT_FIT_STEP_NO_ARMRESTS) return armrests ? StepUse::kTry : StepUse::kSkip;
  if (s.fit.model != SEAT_MODEL_ADVANCED) return StepUse::kEnd;
  if (step == SEAT_FIT_STEP_MERGED_LEGS) variant.merge_legs = true;
  if (step == SEAT_FIT_STEP_LEG_REST) {
    if (!legs_stretched_out(body)) return StepUse::kSkip;
    variant.leg_rest = true;
  }
  if (step == SEAT_FIT_STEP_NARROW_OUTER) variant.narrow_outer = true;
  if (step == SEAT_FIT_STEP_SKELETON_ROWS) variant.skeleton_rows = offending;
  return StepUse::kTry;
}

// The template rows with a supporting face over the planarity the seat
// must keep: the rows the last step rebuilds when the ladder is climbed for
// planar faces. Every row when none is found.
uint32_t non_planar_rows(const SeatGrid& g, bool border) {
  return template_rows_where(g, border, [&g](size_t, uint32_t r, uint32_t c) {
    if (g.face(r, c).kind != SEAT_FACE_SUPPORT) return false;
    const std::array<uint32_t, 4> q = g.quad(r, c);
    return quad_planarity(g.vertices[q[0]], g.vertices[q[1]], g.vertices[q[2]], g.vertices[q[3]]) >
           kMaxSupportPlanarity;
  });
}

// The peak pressure a seat the ladder gives for planar faces may reach when
// it is above the peak of the seat it replaces: 1.5 times the 6.66 kPa
// measured on office chairs (docs/references.md): the bound a rescued seat
// keeps against the median seat of the sitting set, which one generation
// cannot know (docs/template.md, "Every real frame", "The fallback ladder").
constexpr double kRescuedPeakBound = 1.5 * 6660.0;  // Pa

// A step's seat replaces a seat with a supporting face over 1 % only when
// its surface is sound, its control mesh's supporting faces are within
// 1 %, the elastic bed still holds a body it held, and its peak pressure
// stays within the rescued seats' bound or below the seat's own.
bool planar_and_sound(const SeatMetrics& before, const GeneratedSeat& after) {
  const SeatMetrics& m = after.metrics;
  return !seat_is_broken(m) && !seat_is_broken(after.smooth.control_metrics) &&
         after.smooth.control_metrics.max_support_planarity <= kMaxSupportPlanarity &&
         !(before.contact_held && !m.contact_held) &&
         m.contact_peak_pressure <= std::max(before.contact_peak_pressure, kRescuedPeakBound);
}

// A valid step's seat taken on as the template's is: optimised, made
// planar, then the weighted fitting and the metrics; returns its control
// mesh (the grid before the weighted fitting).
SeatGrid finish_planar_attempt(const PosedBody& body, const ImportanceMap& map,
                               const SeatSettings& s, SeatJudge& judge, const Progress& progress,
                               GeneratedSeat& attempt) {
  const GeneratedSeat fitted_attempt = attempt;
  optimize_stage(s, judge, progress, attempt);
  planar_stage(s, judge, progress, fitted_attempt, attempt);
  SeatGrid control = attempt.grid;
  weighted_fitting_stage(body, map, s, judge, progress, attempt);
  return control;
}

}  // namespace

bool seat_is_broken(const SeatMetrics& m) { return m.penetrating_vertices > 0 || m.validity != 0; }

void climb_fallback_ladder(const PosedBody& body, const ImportanceMap& map, const SeatSettings& s,
                           const SeatGrid& fitted, SeatJudge& judge, const Progress& progress,
                           GeneratedSeat& out) {
  if (!seat_is_broken(out.metrics)) return;
  const std::array<uint32_t, 2> template_codes = out.armrests;
  const bool armrests = (out.grid.structure & kArmrestBits) != 0;
  TemplateVariant variant;
  uint32_t offending = offending_rows(out, s.fit.border);
  for (uint32_t step = SEAT_FIT_STEP_NO_ARMRESTS; step <= SEAT_FIT_STEP_SKELETON_ROWS; ++step) {
    const StepUse use = add_step(step, body, s, armrests, offending, variant);
    if (use == StepUse::kEnd) break;
    if (use == StepUse::kSkip) continue;
    GeneratedSeat attempt;
    try_step(body, map, s, fitted, variant, judge, progress, attempt);
    if (seat_is_broken(attempt.metrics)) {
      offending = offending_rows(attempt, s.fit.border);
      continue;
    }
    out = std::move(attempt);
    out.fit_step = step;
    mark_dropped_armrests(out, template_codes);
    return;
  }
}

void climb_for_planar_faces(const PosedBody& body, const ImportanceMap& map, const SeatSettings& s,
                            const SeatGrid& fitted, const SeatGrid& control, SeatJudge& judge,
                            const Progress& progress, GeneratedSeat& out) {
  if (!s.fit.optimize || seat_is_broken(out.metrics) ||
      out.smooth.control_metrics.max_support_planarity <= kMaxSupportPlanarity)
    return;
  const Progress held = progress.held_at(SEAT_STAGE_METRICS, 0.0);
  const bool armrests = (out.grid.structure & kArmrestBits) != 0;
  TemplateVariant variant;
  uint32_t offending = non_planar_rows(control, s.fit.border);
  for (uint32_t step = SEAT_FIT_STEP_NO_ARMRESTS; step <= SEAT_FIT_STEP_SKELETON_ROWS; ++step) {
    const StepUse use = add_step(step, body, s, armrests, offending, variant);
    if (use == StepUse::kEnd) break;
    if (use == StepUse::kSkip || step <= out.fit_step) continue;
    GeneratedSeat attempt;
    try_step(body, map, s, fitted, variant, judge, held, attempt);
    if (seat_is_broken(attempt.metrics)) {
      offending = offending_rows(attempt, s.fit.border);
      continue;
    }
    attempt.fit_step = step;
    mark_dropped_armrests(attempt, out.armrests);
    attempt.fit_seconds = out.fit_seconds;
    const SeatGrid attempt_control = finish_planar_attempt(body, map, s, judge, held, attempt);
    if (planar_and_sound(out.metrics, attempt)) {
      out = std::move(attempt);
      return;
    }
    offending = non_planar_rows(attempt_control, s.fit.border);
  }
}

const char* fit_step_name(int32_t step) noexcept {
  static const char* const kNames[] = {"template", "no_armrests",  "merged_legs",
                                       "leg_rest", "narrow_outer", "skeleton_rows"};
  if (step < 0 || step >= static_cast<int32_t>(sizeof kNames / sizeof kNames[0])) return "unknown";
  return kNames[step];
}

}  // namespace seat
