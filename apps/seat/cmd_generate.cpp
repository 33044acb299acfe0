// seat generate: the template seat fitted to one body, with its metrics.
//   seat generate [body options of seat body, --model FILE [--model-roles T]]
//                 [-o seat.obj] [--body-out PREFIX] [--json] [--png FILE] [--plain-body]
//                 [--glb FILE] [--stl FILE [--thickness MM]]
//                 [--seed N] [--model-variant advanced|initial] [--no-armrests]
//                 [--no-border] [--allow-invalid] [--no-optimize] [--fs F] [--fd F]
//                 [--optimize-iterations N] [--repeat N] [importance options]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "body_io.h"
#include "body_source.h"
#include "commands.h"
#include "pressure_map.h"
#include "seat.h"
#include "seat_files.h"
#include "seat_glb.h"
#include "seat_run.h"
#include "seat_stl.h"

namespace seat_app {
namespace {

constexpr int kExitUnsupportedPose = 3;
constexpr double kPaPerKpa = 1000, kCm2PerM2 = 1e4, kMmPerM = 1000;

struct GenerateOptions {
  BodySourceOptions source;
  ImportanceOptions importance;
  SeatOptions seat;
  std::string out = "seat.obj", cage_out, body_out, png, glb, stl;
  double thickness_mm = 10;
  bool json = false, plain_body = false;
  int repeat = 1;
};

int report_failure(const SeatRun& run) {
  std::fprintf(stderr, "seat: generate: %s: %s\n", seat_status_string(run.status),
               run.message.c_str());
  return run.status == SEAT_ERR_UNSUPPORTED_POSE ? kExitUnsupportedPose : 1;
}

bool is_manikin(const BodySourceOptions& o) {
  return o.model.empty() && o.paths.empty() && o.input.empty();
}

// The fixture format's stature and rest volume are the standing body's: for
// the manikin (in a pose or a BVH frame), the same manikin standing.
void add_rest_measures(seat_context_t* ctx, const BodySourceOptions& o, FixtureSource& source) {
  BodySourceOptions standing = o;
  standing.bvh.clear();
  standing.pose = seat_pose_name(SEAT_POSE_STANDING);
  MadeBody rest;
  if (make_manikin_body(ctx, standing, &rest) != 0) return;
  seat_body_stats_t stats{};
  stats.struct_size = sizeof stats;
  if (seat_body_stats(rest.body.get(), &stats) != SEAT_OK) return;
  source.stature_m = stats.height;
  source.rest_volume_m3 = stats.volume;
}

// PREFIX.obj + PREFIX.skel.json in the fixture format, in seat's frame.
bool write_body_out(seat_context_t* ctx, const GenerateOptions& o, const MadeBody& made,
                    const BodyArrays& body) {
  FixtureSource source;
  source.description = made.description;
  source.joint_names = made.joint_names;
  if (is_manikin(o.source)) add_rest_measures(ctx, o.source, source);
  std::string stem = o.body_out;
  if (stem.size() > 4 && stem.compare(stem.size() - 4, 4, ".obj") == 0)
    stem.resize(stem.size() - 4);
  const std::string name = stem.substr(stem.find_last_of('/') + 1);
  std::string error;
  if (write_fixture(stem, name, body, &error, source)) return true;
  std::fprintf(stderr, "seat: generate: %s\n", error.c_str());
  return false;
}

std::string picture_title(const std::string& name, const seat_metrics_t& m) {
  char text[160];
  // short: the title is cut at the picture's edge, and the font has no % sign
  std::snprintf(text, sizeof text, "%s  ts %.2f  weight %.0f pct  %.1f kpa", name.c_str(),
                m.support_fraction, 100 * m.supported_weight_share,
                m.contact_mean_pressure_pa / kPaPerKpa);
  return text;
}

bool write_outputs(const GenerateOptions& o, const MadeBody& made, const BodyArrays& body,
                   const SeatRun& run, const SolidMesh& solid, const nlohmann::json& report) {
  std::string error;
  const SeatRun surface = surface_as_run(run);
  bool ok = o.out.empty() || write_seat_obj(o.out, made.name, surface, &error);
  if (ok && !o.cage_out.empty()) ok = write_seat_obj(o.cage_out, made.name, run, &error);
  if (ok && !o.png.empty()) {
    std::vector<double> seat_vertices = surface.vertices;
    points_to_seat_frame(made.frame, seat_vertices);
    ok = write_seat_picture(o.png, picture_title(made.name, run.metrics), seat_vertices, surface,
                            body, o.plain_body, &error);
  }
  if (ok && !o.glb.empty()) ok = write_seat_glb(o.glb, body, run, made.frame, report, &error);
  if (ok && !o.stl.empty()) {
    const std::string header = "seat generate: " + made.name + ", solid of the seat, mm, Z up";
    ok = write_binary_stl(o.stl, header, solid, &error);
  }
  if (!ok) std::fprintf(stderr, "seat: generate: %s\n", error.c_str());
  return ok;
}

// ---------------------------------------------------------------------------
// reports

nlohmann::json structure_json(uint32_t s) {
  return {{"bits", s},
          {"stool", (s & SEAT_STRUCTURE_STOOL) != 0},
          {"merged_feet", (s & SEAT_STRUCTURE_MERGED_FEET) != 0},
          {"merged_shins", (s & SEAT_STRUCTURE_MERGED_SHINS) != 0},
          {"merged_thighs", (s & SEAT_STRUCTURE_MERGED_THIGHS) != 0},
          {"armrest_left", (s & SEAT_STRUCTURE_ARMREST_LEFT) != 0},
          {"armrest_right", (s & SEAT_STRUCTURE_ARMREST_RIGHT) != 0},
          {"headrest", (s & SEAT_STRUCTURE_HEADREST) != 0},
          {"leg_rest", (s & SEAT_STRUCTURE_LEG_REST) != 0},
          {"kneeling", (s & SEAT_STRUCTURE_KNEELING) != 0},
          {"code", structure_code(s)}};
}

nlohmann::json validity_json(const seat_metrics_t& m) {
  return {{"valid", m.validity == 0},
          {"bits", m.validity},
          {"self_intersection", (m.validity & SEAT_INVALID_SELF_INTERSECTION) != 0},
          {"non_convex", (m.validity & SEAT_INVALID_NON_CONVEX) != 0},
          {"short_edge", (m.validity & SEAT_INVALID_SHORT_EDGE) != 0},
          {"self_intersecting_faces", m.self_intersecting_faces},
          {"non_convex_faces", m.non_convex_faces},
          {"short_edges", m.short_edges},
          {"self_intersecting_triangle_pairs", m.self_intersecting_triangle_pairs},
          {"max_planarity", m.max_planarity},
          {"max_support_planarity", m.max_support_planarity},
          {"words", validity_words(m)}};
}

nlohmann::json load_share_json(const double* share) {
  return {{"seat_pan", share[SEAT_LOAD_SEAT_PAN]}, {"back", share[SEAT_LOAD_BACK]},
          {"feet", share[SEAT_LOAD_FEET]},         {"shins", share[SEAT_LOAD_SHINS]},
          {"arms", share[SEAT_LOAD_ARMS]},         {"other", share[SEAT_LOAD_OTHER]}};
}

nlohmann::json metrics_json(const seat_metrics_t& m) {
  return {{"rows", m.rows},
          {"total_support", m.total_support},
          {"total_importance", m.total_importance},
          {"support_fraction", m.support_fraction},
          {"supported_vertices", m.supported_vertices},
          {"supported_weight_share", m.supported_weight_share},
          {"supported_force_share", m.supported_force_share},
          {"penetration_mm", m.penetration_m * kMmPerM},
          {"penetrating_vertices", m.penetrating_vertices},
          {"min_edge_length_m", m.min_edge_length_m},
          {"contact_held", m.contact_held != 0},
          {"contact_load_n", m.contact_load_n},
          {"contact_weight_share", m.contact_weight_share},
          {"contact_area_cm2", m.contact_area_m2 * kCm2PerM2},
          {"contact_mean_pressure_kpa", m.contact_mean_pressure_pa / kPaPerKpa},
          {"contact_peak_pressure_kpa", m.contact_peak_pressure_pa / kPaPerKpa},
          {"contact_sink_mm", m.contact_sink_m * kMmPerM},
          {"contact_load_share", load_share_json(m.contact_load_share)},
          {"contact_iterations", m.contact_iterations}};
}

nlohmann::json weighted_fitting_json(const seat_metrics_t& m) {
  return {{"status", surface_status_name(m.surface_status)},
          {"iterations", m.surface_iterations},
          {"refits", m.surface_refits},
          {"distance_before_mm", m.surface_distance_before_m * kMmPerM},
          {"distance_after_mm", m.surface_distance_after_m * kMmPerM},
          {"first_fit",
           {{"validity", m.surface_first_validity},
            {"self_intersecting_triangle_pairs", m.surface_first_self_intersecting_triangle_pairs},
            {"penetrating_vertices", m.surface_first_penetrating_vertices},
            {"penetration_mm", m.surface_first_penetration_m * kMmPerM}}},
          {"control_mesh",
           {{"total_support", m.control_total_support},
            {"supported_weight_share", m.control_supported_weight_share},
            {"penetration_mm", m.control_penetration_m * kMmPerM},
            {"penetrating_vertices", m.control_penetrating_vertices},
            {"validity", m.control_validity},
            {"self_intersecting_faces", m.control_self_intersecting_faces},
            {"contact_load_n", m.control_contact_load_n},
            {"contact_area_cm2", m.control_contact_area_m2 * kCm2PerM2},
            {"contact_mean_pressure_kpa", m.control_contact_mean_pressure_pa / kPaPerKpa},
            {"contact_peak_pressure_kpa", m.control_contact_peak_pressure_pa / kPaPerKpa},
            {"contact_sink_mm", m.control_contact_sink_m * kMmPerM},
            {"contact_load_share", load_share_json(m.control_contact_load_share)},
            {"max_planarity", m.control_max_planarity},
            {"max_support_planarity", m.control_max_support_planarity}}}};
}

nlohmann::json optimize_json(const seat_metrics_t& m) {
  return {{"status", optimize_status_name(m.optimize_status)},
          {"iterations", m.optimize_iterations},
          {"visual_error_before", m.visual_error_before},
          {"visual_error_after", m.visual_error_after},
          {"total_support_before", m.total_support_before},
          {"supported_weight_share_before", m.supported_weight_share_before},
          {"kept_share", m.optimize_kept_share},
          {"edge_shortfall_mm", m.edge_shortfall_m * kMmPerM},
          {"base_height_violation_mm", m.base_height_violation_m * kMmPerM},
          {"base_lift_mm", m.base_lift_m * kMmPerM},
          {"rectangle_deviation_mm", m.rectangle_deviation_m * kMmPerM},
          {"order_violations", m.order_violations}};
}

nlohmann::json params_json(const SeatOptions& o) {
  const seat_generate_params_t p = generate_params(o);
  return {{"model", o.model_variant},     {"seed", o.seed},
          {"no_armrests", o.no_armrests}, {"no_border", o.no_border},
          {"headrest", o.headrest},       {"allow_invalid", o.allow_invalid},
          {"no_optimize", o.no_optimize}, {"smoothing_factor", p.smoothing_factor},
          {"data_factor", p.data_factor}, {"optimize_iterations", p.optimize_iterations}};
}

nlohmann::json planes_json(const std::vector<seat_plane_t>& planes) {
  nlohmann::json out = nlohmann::json::array();
  for (const seat_plane_t& p : planes) {
    out.push_back({{"part", part_name(p.part)},
                   {"column", p.column},
                   {"method", fit_method_name(p.method)},
                   {"centre", {p.centre[0], p.centre[1], p.centre[2]}},
                   {"normal", {p.normal[0], p.normal[1], p.normal[2]}},
                   {"supported_weight", p.supported_weight}});
  }
  return out;
}

nlohmann::json face_counts_json(const std::vector<seat_face_t>& faces) {
  nlohmann::json counts = nlohmann::json::object();
  for (int32_t kind = SEAT_FACE_SUPPORT; kind <= SEAT_FACE_GROUND; ++kind)
    counts[face_kind_name(kind)] = 0;
  for (const seat_face_t& f : faces)
    counts[face_kind_name(f.kind)] = counts[face_kind_name(f.kind)].get<int>() + 1;
  return counts;
}

nlohmann::json outputs_json(const GenerateOptions& o) {
  auto path_or_null = [](const std::string& p) {
    return p.empty() ? nlohmann::json(nullptr) : nlohmann::json(p);
  };
  return {{"obj", path_or_null(o.out)},
          {"png", path_or_null(o.png)},
          {"glb", path_or_null(o.glb)},
          {"stl", path_or_null(o.stl)},
          {"body_out", path_or_null(o.body_out)}};
}

// What --json prints; the glTF's extras carry it without the times and the
// outputs (so the same seat gives the same file).
nlohmann::json seat_report(const GenerateOptions& o, const MadeBody& made, const BodyArrays& body,
                           const SeatRun& run, const SolidMesh& solid) {
  const seat_metrics_t& m = run.metrics;
  nlohmann::json out = {{"name", made.name},
                        {"body",
                         {{"vertices", body.stats.vertex_count},
                          {"triangles", body.stats.triangle_count},
                          {"mass_kg", body.stats.mass_kg}}},
                        {"params", params_json(o.seat)},
                        {"grid",
                         {{"rows", run.rows},
                          {"cols", run.cols},
                          {"faces", run.rows * run.cols},
                          {"vertices", (run.rows + 1) * (run.cols + 1)},
                          {"fitted_rows", m.rows},
                          {"extra_faces", run.extra_faces},
                          {"faces_by_kind", face_counts_json(run.faces)}}},
                        {"structure", structure_json(m.structure)},
                        {"fit",
                         {{"step", seat_fit_step_name(m.fit_step)},
                          {"armrest_left", seat_armrest_reason_name(m.armrest_left)},
                          {"armrest_right", seat_armrest_reason_name(m.armrest_right)}}},
                        {"metrics", metrics_json(m)},
                        {"validity", validity_json(m)},
                        {"optimize", optimize_json(m)},
                        {"weighted_fitting", weighted_fitting_json(m)},
                        {"surface",
                         {{"rows", run.surface_rows},
                          {"cols", run.surface_cols},
                          {"faces", run.surface_rows * run.surface_cols},
                          {"vertices", (run.surface_rows + 1) * (run.surface_cols + 1)}}},
                        {"planes", planes_json(run.planes)}};
  if (!o.stl.empty()) out["solid"] = solid_json(solid);
  return out;
}

void print_json(const GenerateOptions& o, const SeatRun& run, nlohmann::json report) {
  report["times_ms"] = {{"importance", run.importance_ms},
                        {"generate", run.generate_ms},
                        {"fit", run.fit_ms},
                        {"optimize", run.optimize_ms},
                        {"weighted_fit", run.metrics.surface_seconds * 1000},
                        {"metrics", run.metrics_ms}};
  report["repeat"] = o.repeat;
  report["outputs"] = outputs_json(o);
  std::printf("%s\n", report.dump(2).c_str());
}

void print_optimization(const SeatOptions& o, const SeatRun& run) {
  const seat_metrics_t& m = run.metrics;
  const char* status = optimize_status_name(m.optimize_status);
  if (m.optimize_status == SEAT_OPTIMIZE_OFF || m.optimize_status == SEAT_OPTIMIZE_SKIPPED_BROKEN) {
    std::printf("%-26s %s%s\n", "optimisation", status,
                m.optimize_status == SEAT_OPTIMIZE_OFF
                    ? " (--no-optimize)"
                    : ": the fitted seat cuts into the body or is invalid");
    return;
  }
  const seat_generate_params_t p = generate_params(o);
  const double total = m.total_importance > 0 ? m.total_importance : 1;
  const double ve0 = m.visual_error_before, ve1 = m.visual_error_after;
  std::printf("%-26s %s, %u iterations, %.2f ms (f_S %g, f_D %g)\n", "optimisation", status,
              m.optimize_iterations, run.optimize_ms, p.smoothing_factor, p.data_factor);
  std::printf(
      "%-26s VE %.2f -> %.2f (%+.1f %%), TS %.3f -> %.3f of the importance, weight "
      "share %.1f -> %.1f %%\n",
      "", ve0, ve1, ve0 > 0 ? 100 * (ve1 - ve0) / ve0 : 0.0, m.total_support_before / total,
      m.total_support / total, 100 * m.supported_weight_share_before,
      100 * m.supported_weight_share);
  std::printf("%-26s kept share %.3g, base lift %.2f mm, edge shortfall %.2f mm\n", "",
              m.optimize_kept_share, m.base_lift_m * kMmPerM, m.edge_shortfall_m * kMmPerM);
}

void print_text(const GenerateOptions& o, const MadeBody& made, const BodyArrays& body,
                const SeatRun& run, const SolidMesh& solid) {
  const seat_metrics_t& m = run.metrics;
  std::printf("seat generate: %s (%llu vertices, %.1f kg); %s model, seed %llu\n",
              made.name.c_str(), (unsigned long long)body.stats.vertex_count, body.stats.mass_kg,
              o.seat.model_variant.c_str(), (unsigned long long)o.seat.seed);
  std::printf("%-26s %u x %u faces, %u x %u vertices", "grid", run.rows, run.cols, run.rows + 1,
              run.cols + 1);
  if (run.extra_faces > 0) std::printf("; %u faces outside it (armrests)", run.extra_faces);
  std::printf("\n");
  std::printf("%-26s %s\n", "structure", structure_words(m).c_str());
  std::printf("%-26s %s\n", "fit step", seat_fit_step_name(m.fit_step));
  std::printf("%-26s left %s, right %s\n", "armrests", seat_armrest_reason_name(m.armrest_left),
              seat_armrest_reason_name(m.armrest_right));
  std::printf("%-26s %.4g of %.4g\n", "total support (TS)", m.total_support, m.total_importance);
  std::printf("%-26s %.3f\n", "support fraction", m.support_fraction);
  std::printf("%-26s %.1f %% of body weight\n", "supported weight share",
              100 * m.supported_weight_share);
  std::printf("%-26s %.1f %%\n", "supported force share", 100 * m.supported_force_share);
  std::printf("%-26s %.1f mm beyond the softness, %llu vertices\n", "penetration",
              m.penetration_m * kMmPerM, (unsigned long long)m.penetrating_vertices);
  std::printf("%-26s load %.1f N, area %.0f cm2, mean %.2f kPa, peak %.2f kPa%s\n",
              "contact (elastic bed)", m.contact_load_n, m.contact_area_m2 * kCm2PerM2,
              m.contact_mean_pressure_pa / kPaPerKpa, m.contact_peak_pressure_pa / kPaPerKpa,
              m.contact_held ? "" : "; NOT HELD: the bed did not carry the body");
  std::printf("%-26s (office chairs measured 2.4 kPa mean, 6.7 kPa peak)\n", "");
  std::printf("%-26s %s\n", "validity", validity_words(m).c_str());
  std::printf("%-26s worst quad %.4f, worst supporting face %.4f\n", "planarity", m.max_planarity,
              m.max_support_planarity);
  print_optimization(o.seat, run);
  std::printf(
      "%-26s importance %.2f, fit %.2f, optimisation %.2f, metrics %.2f (seat_generate %.2f; "
      "median of %d)\n",
      "times ms", run.importance_ms, run.fit_ms, run.optimize_ms, run.metrics_ms, run.generate_ms,
      o.repeat);
  if (!o.stl.empty()) {
    std::printf("%-26s %.1f mm thick, %.0f cm3, %.0f x %.0f x %.0f mm, %zu triangles\n", "solid",
                solid.thickness_m * kMmPerM, solid.volume_m3 * 1e6,
                (solid.hi[0] - solid.lo[0]) * kMmPerM, (solid.hi[1] - solid.lo[1]) * kMmPerM,
                (solid.hi[2] - solid.lo[2]) * kMmPerM, solid.triangles.size() / 3);
  }
  std::string wrote;
  for (const std::string* file : {&o.out, &o.png, &o.glb, &o.stl})
    if (!file->empty()) wrote += (wrote.empty() ? "" : ", ") + *file;
  if (!o.body_out.empty()) wrote += (wrote.empty() ? "" : ", ") + o.body_out + ".{obj,skel.json}";
  if (!wrote.empty()) std::printf("%-26s %s\n", "wrote", wrote.c_str());
}

// ---------------------------------------------------------------------------

int run_generate_with(seat_context_t* ctx, const GenerateOptions& o) {
  seat_importance_params_t importance;
  if (!importance_params(o.importance, &importance)) return 2;
  MadeBody made;
  if (const int status = make_one_body(ctx, o.source, "generate", &made)) return status;
  BodyArrays body = read_body(made.body.get());
  body_to_seat_frame(made.frame, body);
  if (!o.body_out.empty() && !write_body_out(ctx, o, made, body)) return 1;
  SeatRun run;
  if (!run_seat(ctx, made.body.get(), importance, generate_params(o.seat), o.repeat, &run)) {
    return report_failure(run);
  }
  // The solid first: a thickness the seat cannot take writes no file at all.
  SolidMesh solid;
  std::string error;
  if (!o.stl.empty() &&
      !make_solid(ctx, run.result.get(), made.frame, o.thickness_mm, &solid, &error)) {
    std::fprintf(stderr, "seat: generate: --stl: %s\n", error.c_str());
    return 1;
  }
  const nlohmann::json report = seat_report(o, made, body, run, solid);
  if (o.json) {
    print_json(o, run, report);
  } else {
    print_text(o, made, body, run, solid);
  }
  return write_outputs(o, made, body, run, solid, report) ? 0 : 1;
}

int run_generate(const GenerateOptions& o) {
  seat_context_t* ctx = nullptr;
  if (seat_context_create(nullptr, &ctx) != SEAT_OK) return 1;
  const int status = run_generate_with(ctx, o);
  seat_context_destroy(ctx);
  return status;
}

}  // namespace

void add_generate_command(CLI::App& app) {
  auto o = std::make_shared<GenerateOptions>();  // owned by the callback, which the app keeps
  CLI::App* c = app.add_subcommand(
      "generate", "fit the template seat to a body: seat.obj, its metrics and a picture");
  add_body_source_options(c, o->source);
  add_seat_options(c, o->seat);
  add_optimize_options(c, o->seat);
  add_weighted_fitting_options(c, o->seat);
  add_importance_options(c, o->importance);
  c->add_option("-o,--out", o->out, "the seat's quads as OBJ (and its .mtl); \"\" for none")
      ->capture_default_str();
  c->add_option("--cage-out", o->cage_out,
                "the control mesh (the grid the weighted fitting moved) as OBJ");
  c->add_option("--body-out", o->body_out,
                "write the posed body as PREFIX.obj + PREFIX.skel.json (the fixture format)");
  c->add_flag("--json", o->json, "print every metric, the grid and the planes as JSON");
  c->add_option("--png", o->png, "a picture of the seat under the body, in four views");
  c->add_flag("--plain-body", o->plain_body, "--png: the body in one colour, not by importance");
  c->add_option("--glb", o->glb,
                "the seat surface, its control mesh and the body as glTF 2.0 binary, coloured by "
                "pressure, the metrics in its extras (docs/viewer.md)");
  CLI::Option* stl =
      c->add_option("--stl", o->stl,
                    "the seat thickened into a printable solid, binary STL in mm (docs/solid.md)");
  c->add_option("--thickness", o->thickness_mm, "--stl: the solid's thickness in mm")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            char* end = nullptr;
            const double mm = std::strtod(text.c_str(), &end);
            if (end == text.c_str() || *end != '\0' || !std::isfinite(mm) || !(mm > 0))
              return "must be a positive number of millimetres, not \"" + text + "\"";
            return "";
          },
          "MM > 0"))
      ->needs(stl);
  c->add_option("--repeat", o->repeat, "time the importance map and the fit over N runs (median)")
      ->check(CLI::Range(1, 1000));
  c->footer(
      "Exit status: 0 a seat was made; 1 the library or a file rejected the input (a body, a\n"
      "thickness the seat cannot take, a path that cannot be written: files are written to a\n"
      "temporary name and renamed, so none is left half-written); 2 a bad command line; 3 the\n"
      "template cannot seat this pose (the message says why).");
  c->callback([o] { throw CLI::RuntimeError(run_generate(*o)); });
}

}  // namespace seat_app
