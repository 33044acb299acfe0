// The fallback ladder (docs/template.md, "The fallback ladder"): a designer's
// changes to a template seat that cuts into the body or is not valid, tried
// in order on top of each other; the first valid seat is kept.
#include "pipeline/fallback_ladder.h"

#include <algorithm>

#include "fit/pose_screening.h"

namespace seat {
namespace {

constexpr uint32_t kArmrestBits = SEAT_STRUCTURE_ARMREST_LEFT | SEAT_STRUCTURE_ARMREST_RIGHT;

// The template rows (SEAT_ROW_*) whose faces, or the ring faces beside
// them, are cut or intersect: the rows the last step rebuilds on the
// skeleton's planes. Every row when none can be told (a non-convex face).
uint32_t offending_rows(const GeneratedSeat& seat, bool border) {
  const SeatGrid& g = seat.grid;
  const SeatMetrics& m = seat.metrics;
  const uint32_t fitted = std::max<uint32_t>(g.fitted_rows, 1);
  const int offset = border ? static_cast<int>(g.rows - fitted) / 2 : 0;
  uint32_t rows = 0;
  for (uint32_t r = 0; r < g.rows; ++r) {
    for (uint32_t c = 0; c < g.cols; ++c) {
      const size_t f = size_t{r} * g.cols + c;
      const bool cut = f < m.face_cuts.per_face.size() && m.face_cuts.per_face[f] > 0;
      const bool crossed = f < m.intersecting_faces.size() && m.intersecting_faces[f] != 0;
      if (!cut && !crossed) continue;
      const int row = std::clamp(static_cast<int>(r) - offset, 0, static_cast<int>(fitted) - 1);
      rows |= 1u << row;
    }
  }
  return rows != 0 ? rows : (1u << fitted) - 1;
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

}  // namespace

bool seat_is_broken(const SeatMetrics& m) { return m.penetrating_vertices > 0 || m.validity != 0; }

void climb_fallback_ladder(const PosedBody& body, const ImportanceMap& map, const SeatSettings& s,
                           const SeatGrid& fitted, SeatJudge& judge, const Progress& progress,
                           GeneratedSeat& out) {
  if (!seat_is_broken(out.metrics)) return;
  const std::array<uint32_t, 2> template_codes = out.armrests;
  const bool advanced = s.fit.model == SEAT_MODEL_ADVANCED;
  TemplateVariant variant;
  uint32_t offending = offending_rows(out, s.fit.border);
  for (uint32_t step = SEAT_FIT_STEP_NO_ARMRESTS; step <= SEAT_FIT_STEP_SKELETON_ROWS; ++step) {
    if (step == SEAT_FIT_STEP_NO_ARMRESTS && !(out.grid.structure & kArmrestBits)) continue;
    if (step > SEAT_FIT_STEP_NO_ARMRESTS && !advanced) break;  // the strip has no leg rows
    if (step == SEAT_FIT_STEP_MERGED_LEGS) variant.merge_legs = true;
    if (step == SEAT_FIT_STEP_LEG_REST) {
      if (!legs_stretched_out(body)) continue;
      variant.leg_rest = true;
    }
    if (step == SEAT_FIT_STEP_NARROW_OUTER) variant.narrow_outer = true;
    if (step == SEAT_FIT_STEP_SKELETON_ROWS) variant.skeleton_rows = offending;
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

const char* fit_step_name(int32_t step) noexcept {
  static const char* const kNames[] = {"template", "no_armrests",  "merged_legs",
                                       "leg_rest", "narrow_outer", "skeleton_rows"};
  if (step < 0 || step >= static_cast<int32_t>(sizeof kNames / sizeof kNames[0])) return "unknown";
  return kNames[step];
}

}  // namespace seat
