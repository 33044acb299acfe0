// seat pressure: the importance map (support pressure) of one body.
//   seat pressure [body options of seat body] [--frictionless] [--mu X]
//                 [--edges K] [--floor] [--front-support] [--through-body] [--cone DEG] [--roles
//                 LIST]
//                 [--repeat N] [--json] [-o OUT.ply] [--png OUT.png]
// seat bench-pressure: the importance map's plausibility and speed table over the pose
// library and fixture bodies (goal: 5 ms for a 12k-vertex body on one core).
#include <algorithm>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench_info.h"
#include "body_io.h"
#include "body_source.h"
#include "commands.h"
#include "option_checks.h"
#include "pressure_map.h"
#include "seat.h"

namespace seat_app {
namespace {

constexpr double kPaPerKpa = 1000;
constexpr double kCm2PerM2 = 1e4;

const char* role_text(int32_t role) {
  const char* name = seat_role_name(role);
  return name ? name : "none";
}

double percent_of_weight(const seat_importance_summary_t& s, double load_n) {
  return s.body_weight_n > 0 ? 100.0 * load_n / s.body_weight_n : 0.0;
}

nlohmann::json params_json(const seat_importance_params_t& p) {
  return {{"frictionless", (p.flags & SEAT_IMPORTANCE_FRICTIONLESS) != 0},
          {"floor", (p.flags & SEAT_IMPORTANCE_FLOOR) != 0},
          {"front_support", (p.flags & SEAT_IMPORTANCE_FRONT_SUPPORT) != 0},
          {"through_body", (p.flags & SEAT_IMPORTANCE_THROUGH_BODY) != 0},
          {"friction_mu", p.friction_mu},
          {"friction_edges", p.friction_edges},
          {"support_cone_deg", p.support_cone_deg},
          {"supported_roles", p.supported_roles}};
}

std::string params_text(const seat_importance_params_t& p) {
  char text[160];
  if (p.flags & SEAT_IMPORTANCE_FRICTIONLESS) {
    std::snprintf(text, sizeof text, "frictionless, cone %g deg", p.support_cone_deg);
  } else {
    std::snprintf(text, sizeof text, "friction mu %g, %u edges, cone %g deg", p.friction_mu,
                  p.friction_edges, p.support_cone_deg);
  }
  std::string out = text;
  if (p.flags & SEAT_IMPORTANCE_FLOOR) out += ", floor";
  if (p.flags & SEAT_IMPORTANCE_FRONT_SUPPORT) out += ", front support";
  if (p.flags & SEAT_IMPORTANCE_THROUGH_BODY) out += ", through the body";
  return out;
}

// Vertical load per body-part group in % of body weight (the bench columns).
nlohmann::json group_percent_json(const seat_importance_summary_t& s) {
  nlohmann::json groups;
  for (const RoleGroup& g : body_part_groups())
    groups[g.name] = percent_of_weight(s, vertical_load(s, g.roles));
  return groups;
}

// ---------------------------------------------------------------------------
// seat pressure

struct PressureOptions {
  BodySourceOptions source;
  ImportanceOptions importance;
  int repeat = 1;
  bool json = false;
  double scale_kpa = 0;  // 0: the peak
  std::string out, png;
};

nlohmann::json role_loads_json(const seat_importance_summary_t& s) {
  nlohmann::json roles = nlohmann::json::object();
  for (int32_t r = 0; r < SEAT_ROLE_COUNT; ++r) {
    if (s.load_per_role_n[r] <= 0 && s.vertical_load_per_role_n[r] == 0) continue;
    roles[seat_role_name(r)] = {
        {"normal_n", s.load_per_role_n[r]},
        {"vertical_n", s.vertical_load_per_role_n[r]},
        {"percent_of_weight", percent_of_weight(s, s.vertical_load_per_role_n[r])}};
  }
  return roles;
}

void print_pressure_json(const std::string& name, const seat_importance_params_t& p,
                         const PressureResult& r, int repeat) {
  const seat_importance_summary_t& s = r.summary;
  const nlohmann::json out = {{"name", name},
                              {"params", params_json(p)},
                              {"vertices", s.vertex_count},
                              {"candidate_vertices", s.candidate_vertices},
                              {"loaded_vertices", s.loaded_vertices},
                              {"iterations", s.iterations},
                              {"compute_ms", r.compute_ms},
                              {"repeat", repeat},
                              {"force_residual_n", s.force_residual_n},
                              {"torque_residual_nm", s.torque_residual_nm},
                              {"body_weight_n", s.body_weight_n},
                              {"total_normal_force_n", s.total_normal_force_n},
                              {"loaded_area_cm2", s.loaded_area_m2 * kCm2PerM2},
                              {"mean_pressure_kpa", s.mean_pressure_pa / kPaPerKpa},
                              {"peak_pressure_kpa", s.peak_pressure_pa / kPaPerKpa},
                              {"peak_vertex", s.peak_vertex},
                              {"peak_role", role_text(s.peak_role)},
                              {"friction_share", s.friction_share},
                              {"roles", role_loads_json(s)},
                              {"vertical_percent_by_part", group_percent_json(s)}};
  std::printf("%s\n", out.dump(2).c_str());
}

void print_role_table(const seat_importance_summary_t& s) {
  std::printf("\n%-14s %10s %11s %9s\n", "role", "normal_N", "vertical_N", "%weight");
  for (int32_t r = 0; r < SEAT_ROLE_COUNT; ++r) {
    if (s.load_per_role_n[r] <= 0 && s.vertical_load_per_role_n[r] == 0) continue;
    std::printf("%-14s %10.2f %11.2f %9.2f\n", seat_role_name(r), s.load_per_role_n[r],
                s.vertical_load_per_role_n[r], percent_of_weight(s, s.vertical_load_per_role_n[r]));
  }
}

void print_pressure_text(const std::string& name, const seat_importance_params_t& p,
                         const PressureResult& r, int repeat) {
  const seat_importance_summary_t& s = r.summary;
  std::printf("seat pressure: %s, %s\n", name.c_str(), params_text(p).c_str());
  std::printf("%-24s %llu\n", "vertices", (unsigned long long)s.vertex_count);
  std::printf("%-24s %llu\n", "candidate vertices", (unsigned long long)s.candidate_vertices);
  std::printf("%-24s %llu\n", "loaded vertices", (unsigned long long)s.loaded_vertices);
  std::printf("%-24s %u\n", "iterations", s.iterations);
  std::printf("%-24s %.3f (median of %d)\n", "compute time ms", r.compute_ms, repeat);
  std::printf("%-24s %.3g\n", "force residual N", s.force_residual_n);
  std::printf("%-24s %.3g\n", "torque residual N m", s.torque_residual_nm);
  std::printf("%-24s %.2f\n", "body weight N", s.body_weight_n);
  std::printf("%-24s %.2f\n", "total normal force N", s.total_normal_force_n);
  std::printf("%-24s %.1f\n", "loaded area cm2", s.loaded_area_m2 * kCm2PerM2);
  std::printf("%-24s %.3f\n", "mean pressure kPa", s.mean_pressure_pa / kPaPerKpa);
  std::printf("%-24s %.3f at vertex %llu\n", "peak pressure kPa", s.peak_pressure_pa / kPaPerKpa,
              (unsigned long long)s.peak_vertex);
  std::printf("%-24s %s\n", "peak role", role_text(s.peak_role));
  std::printf("%-24s %.4f\n", "friction share", s.friction_share);
  print_role_table(s);
}

std::string picture_title(const std::string& name, const seat_importance_summary_t& s) {
  char text[160];
  std::snprintf(text, sizeof text, "%s  mean %.2f kPa  peak %.1f kPa", name.c_str(),
                s.mean_pressure_pa / kPaPerKpa, s.peak_pressure_pa / kPaPerKpa);
  return text;
}

// The PLY and the picture are in seat's frame, whatever frame a --model body came in.
bool write_pressure_outputs(const PressureOptions& o, const MadeBody& made,
                            const PressureResult& r) {
  if (o.out.empty() && o.png.empty()) return true;
  BodyArrays b = read_body(made.body.get());
  body_to_seat_frame(made.frame, b);
  const std::string& name = made.name;
  const double scale_pa = o.scale_kpa > 0 ? o.scale_kpa * kPaPerKpa : r.summary.peak_pressure_pa;
  std::string error;
  if ((!o.out.empty() && !write_pressure_ply(o.out, b, r.pressure, scale_pa, &error)) ||
      (!o.png.empty() && !write_pressure_picture(o.png, picture_title(name, r.summary), b,
                                                 r.pressure, scale_pa, &error))) {
    std::fprintf(stderr, "seat: %s\n", error.c_str());
    return false;
  }
  return true;
}

int run_pressure_with(seat_context_t* ctx, const PressureOptions& o) {
  seat_importance_params_t params;
  if (!importance_params(o.importance, &params)) return 2;
  MadeBody made;
  if (const int status = make_one_body(ctx, o.source, "pressure", &made)) return status;
  PressureResult result;
  if (!compute_pressure(ctx, made.body.get(), params, o.repeat, made.name, &result)) return 1;
  if (o.json) {
    print_pressure_json(made.name, params, result, o.repeat);
  } else {
    print_pressure_text(made.name, params, result, o.repeat);
  }
  return write_pressure_outputs(o, made, result) ? 0 : 1;
}

int run_pressure(const PressureOptions& o) {
  seat_context_t* ctx = nullptr;
  if (seat_context_create(nullptr, &ctx) != SEAT_OK) return 2;
  const int status = run_pressure_with(ctx, o);
  seat_context_destroy(ctx);
  return status;
}

// ---------------------------------------------------------------------------
// seat bench-pressure

struct BenchPressureOptions {
  std::vector<std::string> paths;
  std::string fixtures_dir;
  ImportanceOptions importance;
  int repeat = 5, vertices = SEAT_MANIKIN_VERTICES_DEFAULT;
  bool json = false, no_poses = false;
};

struct BenchRow {
  std::string name;
  PressureResult result;
};

bool bench_body(seat_context_t* ctx, const seat_body_t* body, const std::string& name,
                const seat_importance_params_t& params, int repeat, std::vector<BenchRow>& rows) {
  BenchRow row;
  row.name = name;
  if (!compute_pressure(ctx, body, params, repeat, name, &row.result)) return false;
  rows.push_back(std::move(row));
  return true;
}

int bench_poses(seat_context_t* ctx, const BenchPressureOptions& o,
                const seat_importance_params_t& params, std::vector<BenchRow>& rows) {
  int failures = 0;
  for (int32_t pose = 0; pose < SEAT_POSE_COUNT; ++pose) {
    BodySourceOptions source;
    source.pose = seat_pose_name(pose);
    source.vertices = o.vertices;
    MadeBody made;
    if (make_manikin_body(ctx, source, &made) != 0 ||
        !bench_body(ctx, made.body.get(), made.name, params, o.repeat, rows)) {
      ++failures;
    }
  }
  return failures;
}

int bench_fixtures(seat_context_t* ctx, const std::vector<std::string>& paths,
                   const BenchPressureOptions& o, const seat_importance_params_t& params,
                   std::vector<BenchRow>& rows) {
  int failures = 0;
  const BodySourceOptions source;  // fixture defaults: the OBJ's normals, mass from volume
  for (const std::string& path : paths) {
    MadeBody made;
    if (!make_fixture_body(ctx, source, path, 1, &made) ||
        !bench_body(ctx, made.body.get(), made.name, params, o.repeat, rows)) {
      ++failures;
    }
  }
  return failures;
}

void print_bench_header(const BenchPressureOptions& o, const seat_importance_params_t& params) {
  std::printf(
      "seat %s pressure benchmark: %s; median of %d runs of seat_importance_compute after one "
      "untimed, one thread\n",
      seat_version_string(), params_text(params).c_str(), o.repeat);
  std::printf("machine: %s; build: %s\n", cpu_model().c_str(), build_type().c_str());
  std::printf("%-28s %6s %4s %8s %9s %9s %8s %6s %6s %-12s", "body", "verts", "iter", "time_ms",
              "force_N", "torque_Nm", "area_cm2", "mean", "peak", "peak_role");
  for (const RoleGroup& g : body_part_groups()) std::printf(" %7s", g.name);
  std::printf("\n%-28s %6s %4s %8s %9s %9s %8s %6s %6s %-12s", "", "", "", "", "", "", "", "kPa",
              "kPa", "");
  for (size_t g = 0; g < body_part_groups().size(); ++g) std::printf(" %7s", "%weight");
  std::printf("\n");
}

void print_bench_row(const BenchRow& row) {
  const seat_importance_summary_t& s = row.result.summary;
  std::printf("%-28s %6llu %4u %8.3f %9.2e %9.2e %8.1f %6.2f %6.2f %-12s", row.name.c_str(),
              (unsigned long long)s.vertex_count, s.iterations, row.result.compute_ms,
              s.force_residual_n, s.torque_residual_nm, s.loaded_area_m2 * kCm2PerM2,
              s.mean_pressure_pa / kPaPerKpa, s.peak_pressure_pa / kPaPerKpa,
              role_text(s.peak_role));
  for (const RoleGroup& g : body_part_groups()) {
    std::printf(" %7.1f", percent_of_weight(s, vertical_load(s, g.roles)));
  }
  std::printf("\n");
}

void print_bench_json(const BenchPressureOptions& o, const seat_importance_params_t& params,
                      const std::vector<BenchRow>& rows) {
  nlohmann::json out_rows = nlohmann::json::array();
  for (const BenchRow& row : rows) {
    const seat_importance_summary_t& s = row.result.summary;
    out_rows.push_back({{"name", row.name},
                        {"vertices", s.vertex_count},
                        {"iterations", s.iterations},
                        {"compute_ms", row.result.compute_ms},
                        {"force_residual_n", s.force_residual_n},
                        {"torque_residual_nm", s.torque_residual_nm},
                        {"loaded_area_cm2", s.loaded_area_m2 * kCm2PerM2},
                        {"mean_pressure_kpa", s.mean_pressure_pa / kPaPerKpa},
                        {"peak_pressure_kpa", s.peak_pressure_pa / kPaPerKpa},
                        {"peak_role", role_text(s.peak_role)},
                        {"friction_share", s.friction_share},
                        {"vertical_percent_by_part", group_percent_json(s)}});
  }
  const nlohmann::json out = {
      {"seat_version", seat_version_string()},
      {"machine", {{"cpu", cpu_model()}, {"build", build_type()}, {"threads", 1}}},
      {"repeat", o.repeat},
      {"params", params_json(params)},
      {"rows", out_rows}};
  std::printf("%s\n", out.dump(2).c_str());
}

int run_bench_pressure(const BenchPressureOptions& o) {
  seat_importance_params_t params;
  if (!importance_params(o.importance, &params)) return 2;
  std::vector<std::string> paths = o.paths;
  if (!o.fixtures_dir.empty()) {
    const std::vector<std::string> found = fixtures_in(o.fixtures_dir, false);
    if (found.empty()) {
      std::fprintf(stderr, "seat: no seated fixture (NAME.obj, not *_rest) in %s\n",
                   o.fixtures_dir.c_str());
      return 2;
    }
    paths.insert(paths.end(), found.begin(), found.end());
  }
  seat_context_t* ctx = nullptr;
  if (seat_context_create(nullptr, &ctx) != SEAT_OK) return 2;
  std::vector<BenchRow> rows;
  int failures = o.no_poses ? 0 : bench_poses(ctx, o, params, rows);
  failures += bench_fixtures(ctx, paths, o, params, rows);
  seat_context_destroy(ctx);
  if (o.json) {
    print_bench_json(o, params, rows);
  } else {
    print_bench_header(o, params);
    for (const BenchRow& row : rows) print_bench_row(row);
  }
  return failures ? 1 : 0;
}

}  // namespace

void add_pressure_command(CLI::App& app) {
  auto o = std::make_shared<PressureOptions>();  // owned by the callback, which the app keeps
  CLI::App* c = app.add_subcommand("pressure", "the importance map: where one body wants support");
  add_body_source_options(c, o->source);
  add_importance_options(c, o->importance);
  c->add_option("--repeat", o->repeat, "time seat_importance_compute over N runs (median)")
      ->check(CLI::Range(1, 1000));
  c->add_flag("--json", o->json, "print the summary as JSON");
  c->add_option("-o,--out", o->out, "write OUT.ply: the body coloured by pressure");
  c->add_option("--png", o->png, "write a picture coloured by pressure");
  c->add_option("--scale-kpa", o->scale_kpa,
                "pressure at the top of the colour ramp (default: the peak)")
      ->check(finite_number(0, 1e6, true));
  c->callback([o] { throw CLI::RuntimeError(run_pressure(*o)); });
}

void add_bench_pressure_command(CLI::App& app) {
  auto o = std::make_shared<BenchPressureOptions>();
  CLI::App* c = app.add_subcommand(
      "bench-pressure", "importance-map plausibility and speed over the pose library and fixtures");
  c->add_option("bodies", o->paths, "fixture bodies: NAME.obj, NAME.skel.json or NAME");
  c->add_option("--fixtures", o->fixtures_dir, "every seated fixture (not *_rest) of this folder");
  add_importance_options(c, o->importance);
  c->add_option("--repeat", o->repeat, "runs per body (median reported)")
      ->check(CLI::Range(1, 1000));
  c->add_option("--vertices", o->vertices, manikin_vertices_help())
      ->check(whole_number(1, INT32_MAX));
  c->add_flag("--no-poses", o->no_poses, "leave out the pose library (fixtures only)");
  c->add_flag("--json", o->json, "print the rows as JSON");
  c->callback([o] { throw CLI::RuntimeError(run_bench_pressure(*o)); });
}

}  // namespace seat_app
