// What `seat generate` and `seat bench-generate` share: the seat options, one
// timed run of importance map + template fit on a body with everything the
// result holds copied out, and the words for its structure and validity bits.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "seat.h"

namespace seat_app {

struct SeatOptions {
  uint64_t seed = 0;
  std::string model_variant = "advanced";
  bool no_armrests = false, no_border = false, allow_invalid = false, headrest = false;
  std::vector<double> floor_height;  // --floor-height H: given once, or not at all
  // the mesh optimisation (docs/optimize.md); 0 keeps the library's default
  bool no_optimize = false;
  double smoothing_factor = 0, data_factor = 0;
  uint32_t optimize_iterations = 0;
  // the weighted fitting (docs/subdivide.md); 0 keeps the library's default
  bool no_weighted_fitting = false, grid_cage = false, generic_patch = false;
  uint32_t subdivision_levels = 0, fit_iterations = 0;
  double fit_smoothing = 0, fit_point_weight = 0, fit_plane_weight = 0, fit_penetration_weight = 0,
         fit_pull_weight = 0;
};

// Registers --seed, --model-variant, --no-armrests, --no-border, --allow-invalid and
// --floor-height.
void add_seat_options(CLI::App* command, SeatOptions& o);

// Registers --no-optimize, --smoothing-factor/--fs, --data-factor/--fd and
// --optimize-iterations (`seat bench` registers its own --fs and --fd list).
void add_optimize_options(CLI::App* command, SeatOptions& o);

// Registers --no-weighted-fitting, --subdiv, --fit-iterations, --fit-smoothing,
// --grid-cage, --generic-patch and the fit's term weights.
void add_weighted_fitting_options(CLI::App* command, SeatOptions& o);

// The parameters the options ask for (CLI11 has checked the variant's name).
seat_generate_params_t generate_params(const SeatOptions& o);

struct ResultDeleter {
  void operator()(seat_result_t* result) const { seat_result_destroy(result); }
};
using ResultHandle = std::unique_ptr<seat_result_t, ResultDeleter>;

struct SeatRun {
  seat_status_t status = SEAT_OK;  // of the call that failed, else SEAT_OK
  std::string failed_call;         // "importance" or "generate"
  std::string message;             // the library's message for the failure
  // medians over the repeats: wall times of the two calls, and the fit,
  // metrics and optimisation times the library measured inside seat_generate
  double importance_ms = 0, generate_ms = 0, fit_ms = 0, metrics_ms = 0, optimize_ms = 0;
  seat_metrics_t metrics{};
  uint32_t rows = 0, cols = 0;
  // The grid's, then those of the faces outside it (seat.h), which number on.
  std::vector<double> vertices;  // ((rows + 1) x (cols + 1) + extra) x 3, the body's units and axes
  std::vector<uint32_t> quads;   // (rows x cols + extra_faces) x 4
  std::vector<seat_face_t> faces;
  uint32_t extra_faces = 0;  // the last ones of faces and quads
  std::vector<seat_plane_t> planes;
  std::vector<double> importance;  // one a body vertex: what the fit weighed
  // The smooth surface (seat.h since 0.7.0): a grid of its own.
  uint32_t surface_rows = 0, surface_cols = 0;
  std::vector<double> surface_vertices, surface_normals;
  std::vector<uint32_t> surface_quads;
  std::vector<uint32_t> surface_control_faces;  // per quad: into faces (the grid's part)
  std::vector<double> surface_pressure;         // per surface vertex, Pa
  // The elastic bed's contact pressure (Pa): one a body vertex, and one a
  // seat vertex (the grid's, then the extra ones, as vertices).
  std::vector<double> body_pressure, seat_pressure;
  // The result itself, for what is made from it later (the solid).
  std::shared_ptr<seat_result_t> result;
};

// The smooth surface as a SeatRun of its own (vertices, quads and, per
// quad, its control face's record), for the writers that take one.
SeatRun surface_as_run(const SeatRun& run);

// Computes the importance map and fits the seat `repeat` times (after one
// untimed warm-up run when repeat > 1) and copies out the last result. False
// when a call failed: out->status, failed_call and message say which and why.
bool run_seat(seat_context_t* ctx, const seat_body_t* body,
              const seat_importance_params_t& importance, const seat_generate_params_t& params,
              int repeat, SeatRun* out);

// Frees the arrays, keeping the status, times and metrics (a bench row's part).
void keep_metrics_only(SeatRun* run);

// "ok", "unsupported: REASON" (short_reason) or "error: STATUS: message".
std::string run_status_words(const SeatRun& run);

// "off", "applied", "skipped_broken", "rejected_cut", "rejected_invalid",
// "rejected_share", "solver_failed", "rejected_unheld" (SEAT_OPTIMIZE_*); "unknown" otherwise.
const char* optimize_status_name(uint32_t status);

// "off", "fitted", "refitted", "limit", "control_mesh", "skipped_broken"
// (SEAT_SURFACE_*); "unknown" otherwise.
const char* surface_status_name(uint32_t status);

// "chair", "stool", with "+arms" / "+arm_l" / "+arm_r", "+merged:fst" (the
// crossed-leg rows merged: feet, shins, thighs) and "+headrest" as the bits say.
std::string structure_code(uint32_t structure);

// The gist of a SEAT_ERR_UNSUPPORTED_POSE message, for a table cell:
// "no seat contact", "cuts 7.8 mm into the body", "has 2 non-convex faces".
std::string short_reason(const std::string& message);

// The same in words, for the text report.
std::string structure_words(const seat_metrics_t& m);

// "valid", or "invalid: 2 self-intersecting faces, 1 short edge".
std::string validity_words(const seat_metrics_t& m);

// "valid" or "invalid:SI,NC,SE" (self-intersection, non-convex, short edge).
std::string validity_code(uint32_t validity);

const char* face_kind_name(int32_t kind);  // "support", ...
const char* part_name(int32_t part);       // "seat", "lower_back", "armrest_left", "none", ...
const char* fit_method_name(int32_t method);

}  // namespace seat_app
