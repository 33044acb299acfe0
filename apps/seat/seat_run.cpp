#include "seat_run.h"
#include "option_checks.h"

#include <chrono>

#include "bench_info.h"
#include "copy_all.h"
#include "pressure_map.h"

namespace seat_app {
namespace {

using Clock = std::chrono::steady_clock;

double milliseconds_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

bool failed(seat_status_t status, seat_context_t* ctx, const char* call, SeatRun* out) {
  if (status == SEAT_OK) return false;
  out->status = status;
  out->failed_call = call;
  out->message = seat_context_last_error(ctx);
  return true;
}

void copy_result(const seat_result_t* result, SeatRun* out) {
  seat_result_grid_dims(result, &out->rows, &out->cols);
  out->vertices = copy_all<double>(result, seat_result_copy_vertices);
  out->quads = copy_all<uint32_t>(result, seat_result_copy_quads);
  out->faces = copy_all<seat_face_t>(result, seat_result_copy_faces);
  out->planes = copy_all<seat_plane_t>(result, seat_result_copy_planes);
  // The faces outside the grid (the initial model's armrests) follow the
  // grid's in each array; their indices already count on from its vertices.
  const std::vector<double> extra_vertices =
      copy_all<double>(result, seat_result_copy_extra_vertices);
  const std::vector<uint32_t> extra_quads =
      copy_all<uint32_t>(result, seat_result_copy_extra_quads);
  const std::vector<seat_face_t> extra_faces =
      copy_all<seat_face_t>(result, seat_result_copy_extra_faces);
  out->vertices.insert(out->vertices.end(), extra_vertices.begin(), extra_vertices.end());
  out->quads.insert(out->quads.end(), extra_quads.begin(), extra_quads.end());
  out->faces.insert(out->faces.end(), extra_faces.begin(), extra_faces.end());
  out->extra_faces = static_cast<uint32_t>(extra_faces.size());
  out->body_pressure = copy_all<double>(result, seat_result_copy_body_contact_pressure);
  out->seat_pressure = copy_all<double>(result, seat_result_copy_seat_contact_pressure);
  out->metrics.struct_size = sizeof out->metrics;
  seat_result_metrics(result, &out->metrics);
  seat_result_surface_dims(result, &out->surface_rows, &out->surface_cols);
  out->surface_vertices = copy_all<double>(result, seat_result_copy_surface_vertices);
  out->surface_normals = copy_all<double>(result, seat_result_copy_surface_normals);
  out->surface_quads = copy_all<uint32_t>(result, seat_result_copy_surface_quads);
  out->surface_control_faces = copy_all<uint32_t>(result, seat_result_copy_surface_control_faces);
  out->surface_pressure = copy_all<double>(result, seat_result_copy_surface_pressure);
}

}  // namespace

SeatRun surface_as_run(const SeatRun& run) {
  SeatRun s;
  s.status = run.status;
  s.metrics = run.metrics;
  s.rows = run.surface_rows;
  s.cols = run.surface_cols;
  s.vertices = run.surface_vertices;
  s.quads = run.surface_quads;
  for (uint32_t f : run.surface_control_faces)
    s.faces.push_back(f < run.faces.size() ? run.faces[f] : seat_face_t{});
  s.seat_pressure = run.surface_pressure;
  s.seat_pressure.resize(s.vertices.size() / 3, 0.0);
  s.importance = run.importance;
  // The faces outside the grid follow: their own vertices after the
  // surface's, and a grid vertex they hang on (a connector's seat edge) as
  // the surface vertex at the same place of the grid (the limit point of
  // that control vertex: the surface is the grid refined k times over).
  const uint32_t grid_vertices = (run.rows + 1) * (run.cols + 1);
  const uint32_t k = run.rows > 0 ? run.surface_rows / run.rows : 1;
  const uint32_t own = static_cast<uint32_t>(s.vertices.size() / 3);
  s.vertices.insert(s.vertices.end(), run.vertices.begin() + 3 * size_t{grid_vertices},
                    run.vertices.end());
  for (size_t i = 4 * size_t{run.rows} * run.cols; i < run.quads.size(); ++i) {
    const uint32_t v = run.quads[i];
    const uint32_t r = v / (run.cols + 1), c = v % (run.cols + 1);
    s.quads.push_back(v >= grid_vertices ? own + (v - grid_vertices)
                                         : r * k * (run.surface_cols + 1) + c * k);
  }
  s.faces.insert(s.faces.end(), run.faces.begin() + size_t{run.rows} * run.cols, run.faces.end());
  s.extra_faces = run.extra_faces;
  s.seat_pressure.resize(s.vertices.size() / 3, 0.0);
  return s;
}

namespace {

void copy_importance(const seat_importance_t* map, SeatRun* out) {
  uint64_t n = 0;
  seat_importance_copy_importance(map, nullptr, 0, &n);
  out->importance.resize(n);
  seat_importance_copy_importance(map, out->importance.data(), n, &n);
}

std::string joined(const std::vector<std::string>& parts, const char* separator) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : separator) + p;
  return out;
}

std::string counted(uint32_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

void add_seat_options(CLI::App* c, SeatOptions& o) {
  c->add_option("--seed", o.seed, "RANSAC sampling seed (default 0)")
      ->check(whole_number(0, UINT64_MAX));
  c->add_option("--model-variant", o.model_variant,
                "advanced (the 3 x 7 grid) or initial (one strip of faces)")
      ->check(CLI::IsMember({"advanced", "initial"}));
  c->add_flag("--no-armrests", o.no_armrests, "never add armrests");
  c->add_flag("--no-border", o.no_border, "no border or ground rings: the fitted grid only");
  c->add_flag("--headrest", o.headrest,
              "initial model: a headrest face on its own, joined by a connector");
  c->add_flag("--allow-invalid", o.allow_invalid,
              "return a seat that cuts into the body or is invalid instead of failing");
  c->add_option("--floor-height", o.floor_height,
                "the floor's height in the body's units, at or below its lowest point (default: "
                "the lowest point)")
      ->expected(1);
}

void add_optimize_options(CLI::App* c, SeatOptions& o) {
  c->add_flag("--no-optimize", o.no_optimize,
              "skip the mesh optimisation (thesis chapter 5): the fitted grid");
  c->add_option("--smoothing-factor,--fs", o.smoothing_factor,
                "f_S, the weight of the smoothness terms (default 1)")
      ->check(finite_number(0.0, 1e6, true));
  c->add_option("--data-factor,--fd", o.data_factor,
                "f_D, the weight of the data terms (default 5; the thesis's alternative is 2)")
      ->check(finite_number(0.0, 1e6, true));
  c->add_option("--optimize-iterations", o.optimize_iterations,
                "the solver's iteration budget (1-1000, default 15)")
      ->check(whole_number(1, 1000));
}

void add_weighted_fitting_options(CLI::App* c, SeatOptions& o) {
  c->add_flag("--no-weighted-fitting", o.no_weighted_fitting,
              "skip the weighted fitting: the surface is the control mesh itself");
  c->add_option("--subdiv", o.subdivision_levels,
                "subdivision steps from the grid to the smooth surface (1-4, default 2)")
      ->check(CLI::Range(1, 4));
  c->add_option("--fit-iterations", o.fit_iterations,
                "the weighted fitting's closest-point iterations (1-100, default 8)")
      ->check(CLI::Range(1, 100));
  c->add_option("--fit-smoothing", o.fit_smoothing,
                "the weight of the fit's thin-plate smoothing term (default 1)")
      ->check(CLI::Range(1e-6, 1e6));
  c->add_flag("--grid-cage", o.grid_cage,
              "fit the grid itself (the thesis's variant), not the grid refined once");
  c->add_flag("--generic-patch", o.generic_patch,
              "fit from a generic rectangular patch spanning the body, not the template's "
              "control mesh (the thesis's comparison, 7.2.4)");
  c->add_option("--fit-point-weight", o.fit_point_weight, "point-to-point distances (default 1)")
      ->check(CLI::Range(1e-6, 1e6));
  c->add_option("--fit-plane-weight", o.fit_plane_weight,
                "point-to-tangent-plane distances (default 1)")
      ->check(CLI::Range(1e-6, 1e6));
  c->add_option("--fit-penetration-weight", o.fit_penetration_weight,
                "the one-sided penalty past the softness (default 1000)")
      ->check(CLI::Range(1e-6, 1e6));
  c->add_option("--fit-pull-weight", o.fit_pull_weight,
                "the pull beyond the supporting distance (default 1)")
      ->check(CLI::Range(1e-6, 1e6));
}

seat_generate_params_t generate_params(const SeatOptions& o) {
  seat_generate_params_t p;
  seat_generate_params_init(&p);
  p.seed = o.seed;
  p.model = o.model_variant == "initial" ? SEAT_MODEL_INITIAL : SEAT_MODEL_ADVANCED;
  if (o.no_armrests) p.flags |= SEAT_GENERATE_NO_ARMRESTS;
  if (o.no_border) p.flags |= SEAT_GENERATE_NO_BORDER;
  if (o.headrest) p.flags |= SEAT_GENERATE_HEADREST;
  if (o.allow_invalid) p.flags |= SEAT_GENERATE_ALLOW_INVALID;
  if (o.no_optimize) p.flags |= SEAT_GENERATE_NO_OPTIMIZE;
  if (!o.floor_height.empty()) {
    p.flags |= SEAT_GENERATE_FLOOR_HEIGHT;
    p.floor_height = o.floor_height.front();
  }
  if (o.smoothing_factor > 0) p.smoothing_factor = o.smoothing_factor;
  if (o.data_factor > 0) p.data_factor = o.data_factor;
  if (o.optimize_iterations > 0) p.optimize_iterations = o.optimize_iterations;
  if (o.no_weighted_fitting) p.flags |= SEAT_GENERATE_NO_WEIGHTED_FITTING;
  if (o.grid_cage) p.flags |= SEAT_GENERATE_GRID_CAGE;
  if (o.generic_patch) p.flags |= SEAT_GENERATE_GENERIC_PATCH;
  if (o.subdivision_levels > 0) p.subdivision_levels = o.subdivision_levels;
  if (o.fit_iterations > 0) p.fit_iterations = o.fit_iterations;
  if (o.fit_smoothing > 0) p.fit_smoothing = o.fit_smoothing;
  if (o.fit_point_weight > 0) p.fit_point_weight = o.fit_point_weight;
  if (o.fit_plane_weight > 0) p.fit_plane_weight = o.fit_plane_weight;
  if (o.fit_penetration_weight > 0) p.fit_penetration_weight = o.fit_penetration_weight;
  if (o.fit_pull_weight > 0) p.fit_pull_weight = o.fit_pull_weight;
  return p;
}

bool run_seat(seat_context_t* ctx, const seat_body_t* body,
              const seat_importance_params_t& importance, const seat_generate_params_t& params,
              int repeat, SeatRun* out) {
  std::vector<double> importance_ms, generate_ms, fit_ms, metrics_ms, optimize_ms;
  ImportanceHandle map;
  ResultHandle result;
  // With repeats, one untimed run first: a host refitting on every slider
  // move runs warm, and the first call of a process pays its first-touch faults.
  const int runs = repeat > 1 ? repeat + 1 : 1;
  for (int r = 0; r < runs; ++r) {
    seat_importance_t* raw_map = nullptr;
    auto t0 = Clock::now();
    if (failed(seat_importance_compute(ctx, body, &importance, &raw_map), ctx, "importance", out))
      return false;
    const double map_ms = milliseconds_since(t0);
    map.reset(raw_map);
    seat_result_t* raw_result = nullptr;
    t0 = Clock::now();
    if (failed(seat_generate(ctx, body, map.get(), &params, &raw_result), ctx, "generate", out)) {
      out->importance_ms = map_ms;  // a bench row still shows what the map cost
      return false;
    }
    const double fit_wall_ms = milliseconds_since(t0);
    result.reset(raw_result);
    if (runs > 1 && r == 0) continue;
    seat_metrics_t m{};
    m.struct_size = sizeof m;
    seat_result_metrics(result.get(), &m);
    importance_ms.push_back(map_ms);
    generate_ms.push_back(fit_wall_ms);
    fit_ms.push_back(1000 * m.fit_seconds);
    metrics_ms.push_back(1000 * m.metrics_seconds);
    optimize_ms.push_back(1000 * m.optimize_seconds);
  }
  out->importance_ms = median(importance_ms);
  out->generate_ms = median(generate_ms);
  out->fit_ms = median(fit_ms);
  out->metrics_ms = median(metrics_ms);
  out->optimize_ms = median(optimize_ms);
  copy_importance(map.get(), out);
  copy_result(result.get(), out);
  out->result.reset(result.release(), ResultDeleter());
  return true;
}

void keep_metrics_only(SeatRun* run) {
  run->vertices = {};
  run->quads = {};
  run->faces = {};
  run->planes = {};
  run->importance = {};
  run->body_pressure = {};
  run->seat_pressure = {};
  run->surface_vertices = {};
  run->surface_normals = {};
  run->surface_quads = {};
  run->surface_control_faces = {};
  run->surface_pressure = {};
  run->result.reset();
}

std::string run_status_words(const SeatRun& run) {
  if (run.status == SEAT_OK) return "ok";
  if (run.status == SEAT_ERR_UNSUPPORTED_POSE) return "unsupported: " + short_reason(run.message);
  return "error: " + std::string(seat_status_string(run.status)) + ": " + run.message;
}

const char* optimize_status_name(uint32_t status) {
  switch (status) {
    case SEAT_OPTIMIZE_OFF:
      return "off";
    case SEAT_OPTIMIZE_APPLIED:
      return "applied";
    case SEAT_OPTIMIZE_SKIPPED_BROKEN:
      return "skipped_broken";
    case SEAT_OPTIMIZE_REJECTED_CUT:
      return "rejected_cut";
    case SEAT_OPTIMIZE_REJECTED_INVALID:
      return "rejected_invalid";
    case SEAT_OPTIMIZE_REJECTED_SHARE:
      return "rejected_share";
    case SEAT_OPTIMIZE_SOLVER_FAILED:
      return "solver_failed";
    case SEAT_OPTIMIZE_REJECTED_UNHELD:
      return "rejected_unheld";
    default:
      return "unknown";
  }
}

std::string short_reason(const std::string& message) {
  std::string reason = message;
  const std::string fitted = "the fitted seat ";
  if (reason.rfind(fitted, 0) == 0) reason.erase(0, fitted.size());
  const size_t mm = reason.find(" mm ");
  if (reason.rfind("cuts ", 0) == 0 && mm != std::string::npos)
    return reason.substr(0, mm) + " mm into the body";
  const size_t colon = reason.find(':');
  return colon == std::string::npos ? reason : reason.substr(0, colon);
}

const char* surface_status_name(uint32_t status) {
  switch (status) {
    case SEAT_SURFACE_OFF:
      return "off";
    case SEAT_SURFACE_FITTED:
      return "fitted";
    case SEAT_SURFACE_REFITTED:
      return "refitted";
    case SEAT_SURFACE_LIMIT:
      return "limit";
    case SEAT_SURFACE_CONTROL_MESH:
      return "control_mesh";
    case SEAT_SURFACE_SKIPPED_BROKEN:
      return "skipped_broken";
    default:
      return "unknown";
  }
}

std::string structure_code(uint32_t s) {
  std::string code = (s & SEAT_STRUCTURE_STOOL) ? "stool" : "chair";
  const bool left = s & SEAT_STRUCTURE_ARMREST_LEFT, right = s & SEAT_STRUCTURE_ARMREST_RIGHT;
  if (left && right)
    code += "+arms";
  else if (left)
    code += "+arm_l";
  else if (right)
    code += "+arm_r";
  std::vector<std::string> merged;
  if (s & SEAT_STRUCTURE_MERGED_FEET) merged.push_back("f");
  if (s & SEAT_STRUCTURE_MERGED_SHINS) merged.push_back("s");
  if (s & SEAT_STRUCTURE_MERGED_THIGHS) merged.push_back("t");
  if (!merged.empty()) code += "+merged:" + joined(merged, "");
  if (s & SEAT_STRUCTURE_HEADREST) code += "+headrest";
  if (s & SEAT_STRUCTURE_LEG_REST) code += "+legrest";
  if (s & SEAT_STRUCTURE_KNEELING) code += "+kneeling";
  return code;
}

std::string structure_words(const seat_metrics_t& m) {
  const uint32_t s = m.structure;
  std::vector<std::string> parts;
  parts.push_back((s & SEAT_STRUCTURE_STOOL)
                      ? "stool (back rows dropped: " + std::to_string(m.rows) + " of 7 rows kept)"
                      : "chair with a back (" + std::to_string(m.rows) + " rows)");
  std::vector<std::string> merged;
  if (s & SEAT_STRUCTURE_MERGED_FEET) merged.push_back("feet");
  if (s & SEAT_STRUCTURE_MERGED_SHINS) merged.push_back("shins");
  if (s & SEAT_STRUCTURE_MERGED_THIGHS) merged.push_back("thighs");
  if (!merged.empty()) parts.push_back("crossed legs: one plane for the " + joined(merged, ", "));
  const bool left = s & SEAT_STRUCTURE_ARMREST_LEFT, right = s & SEAT_STRUCTURE_ARMREST_RIGHT;
  parts.push_back(left && right ? "armrests left and right"
                  : left        ? "an armrest on the left"
                  : right       ? "an armrest on the right"
                                : "no armrests");
  if (s & SEAT_STRUCTURE_HEADREST) parts.push_back("a headrest");
  if (s & SEAT_STRUCTURE_LEG_REST) parts.push_back("a leg rest under the stretched-out legs");
  if (s & SEAT_STRUCTURE_KNEELING) parts.push_back("a kneeling seat: a pad under the shins");
  return joined(parts, "; ");
}

std::string validity_words(const seat_metrics_t& m) {
  if (m.validity == 0) return "valid";
  std::vector<std::string> why;
  if (m.validity & SEAT_INVALID_SELF_INTERSECTION)
    why.push_back(
        counted(m.self_intersecting_faces, "self-intersecting face", "self-intersecting faces"));
  if (m.validity & SEAT_INVALID_NON_CONVEX)
    why.push_back(counted(m.non_convex_faces, "non-convex face", "non-convex faces"));
  if (m.validity & SEAT_INVALID_SHORT_EDGE)
    why.push_back(counted(m.short_edges, "short edge", "short edges"));
  return "invalid: " + joined(why, ", ");
}

std::string validity_code(uint32_t v) {
  if (v == 0) return "valid";
  std::vector<std::string> why;
  if (v & SEAT_INVALID_SELF_INTERSECTION) why.push_back("SI");
  if (v & SEAT_INVALID_NON_CONVEX) why.push_back("NC");
  if (v & SEAT_INVALID_SHORT_EDGE) why.push_back("SE");
  return "invalid:" + joined(why, ",");
}

const char* face_kind_name(int32_t kind) {
  switch (kind) {
    case SEAT_FACE_SUPPORT:
      return "support";
    case SEAT_FACE_CONNECTOR:
      return "connector";
    case SEAT_FACE_ARMREST:
      return "armrest";
    case SEAT_FACE_BORDER:
      return "border";
    case SEAT_FACE_GROUND:
      return "ground";
    default:
      return "unknown";
  }
}

const char* part_name(int32_t part) {
  static const char* const kRows[SEAT_ROW_COUNT] = {
      "feet", "shins", "thighs", "seat", "lower_back", "middle_back", "upper_back"};
  if (part >= 0 && part < SEAT_ROW_COUNT) return kRows[part];
  switch (part) {
    case SEAT_PART_ARMREST_LEFT:
      return "armrest_left";
    case SEAT_PART_ARMREST_RIGHT:
      return "armrest_right";
    case SEAT_PART_HEADREST:
      return "headrest";
    default:
      return "none";
  }
}

const char* fit_method_name(int32_t method) {
  switch (method) {
    case SEAT_FIT_PCA:
      return "pca";
    case SEAT_FIT_RANSAC:
      return "ransac";
    case SEAT_FIT_FIXED_RANSAC:
      return "fixed_ransac";
    default:
      return "unknown";
  }
}

}  // namespace seat_app
