#include "body_source.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>

#include "assimp_reader.h"
#include "fixture_reader.h"
#include "option_checks.h"
#include "retarget.h"

namespace seat_app {
namespace {

using Clock = std::chrono::steady_clock;

double milliseconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// "male", "female" or a number from 0 (male) to 1 (female); NaN when neither.
double female_from_text(const std::string& text) {
  if (text == "male") return 0.0;
  if (text == "female") return 1.0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' ? v : NAN;
}

// Aims the manikin's bones at one BVH frame; the directions must outlive p.
bool aim_at_bvh_frame(const BodySourceOptions& o, std::vector<double>& directions,
                      seat_manikin_params_t& p) {
  try {
    directions = bvh_bone_directions(o.bvh, o.frame, o.role_table, o.role_map);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seat: %s\n", e.what());
    return false;
  }
  p.pose = SEAT_POSE_STANDING;  // every mapped bone is then aimed from the rest pose
  p.bone_directions = {directions.data(), SEAT_ROLE_COUNT, 0, SEAT_SCALAR_F64, 3};
  return true;
}

// --bone ROLE=X,Y,Z (seat_manikin_params_t.bone_directions): each named
// bone turned onto that direction after the pose or the clip's frame. False
// after printing a spec it cannot read.
bool aim_named_bones(const std::vector<std::string>& specs, std::vector<double>& directions,
                     seat_manikin_params_t& p) {
  if (specs.empty()) return true;
  directions.resize(3 * SEAT_ROLE_COUNT, 0.0);
  for (const std::string& spec : specs) {
    const size_t eq = spec.find('=');
    int32_t role = 0;
    for (int32_t r = 1; r < SEAT_ROLE_COUNT && eq != std::string::npos; ++r)
      if (spec.compare(0, eq, seat_role_name(r)) == 0) role = r;
    double d[3];
    char tail = 0;
    if (role == 0 ||
        std::sscanf(spec.c_str() + eq + 1, "%lf,%lf,%lf%c", &d[0], &d[1], &d[2], &tail) != 3) {
      std::fprintf(stderr, "seat: --bone \"%s\": expected ROLE=X,Y,Z with a role name (thigh_l)\n",
                   spec.c_str());
      return false;
    }
    std::copy(d, d + 3, directions.begin() + 3 * role);
  }
  p.bone_directions = {directions.data(), SEAT_ROLE_COUNT, 0, SEAT_SCALAR_F64, 3};
  return true;
}

}  // namespace

std::string manikin_vertices_help() {
  char text[64];
  std::snprintf(text, sizeof text, "manikin resolution (%d-%d)", SEAT_MANIKIN_VERTICES_MIN,
                SEAT_MANIKIN_VERTICES_MAX);
  return text;
}

std::string manikin_stature_help() {
  char text[64];
  std::snprintf(text, sizeof text, "standing height in metres (%.2f-%.2f)",
                SEAT_MANIKIN_STATURE_MIN_M, SEAT_MANIKIN_STATURE_MAX_M);
  return text;
}

std::string manikin_mass_help() {
  char text[96];
  std::snprintf(text, sizeof text,
                "mass in kg (manikin: %g-%g, default %g; fixtures: default volume x 1010)",
                SEAT_MANIKIN_MASS_MIN_KG, SEAT_MANIKIN_MASS_MAX_KG, SEAT_MANIKIN_MASS_DEFAULT_KG);
  return text;
}

void add_body_source_options(CLI::App* c, BodySourceOptions& o) {
  c->add_option("fixtures", o.paths,
                "bodies in the fixture format: NAME.obj, NAME.skel.json or NAME");
  c->add_option("--input", o.input, "a body in the fixture format: NAME.obj");
  c->add_option("--skel", o.skel, "its skeleton: NAME.skel.json");
  CLI::Option* bvh = c->add_option("--bvh", o.bvh, "the manikin in a frame of this BVH clip");
  c->add_option("--frame", o.frame, "the BVH frame (0-based)")
      ->check(whole_number(0, INT32_MAX))
      ->needs(bvh);
  c->add_option("--role-table", o.role_table,
                "BVH joint names: auto, cmu, makehuman, mixamo, none");
  c->add_option("--role-map", o.role_map, "a file of 'JointName role' lines overriding the table");
  c->add_option("--sex", o.sex, "male, female, or 0 (male) .. 1 (female)");
  c->add_option("--stature", o.stature, manikin_stature_help())->check(finite_number(0, 1e3, true));
  c->add_option("--mass", o.mass_kg, manikin_mass_help())->check(finite_number(0, 1e6, true));
  c->add_option("--pose", o.pose, "a pose of the library, by name or number");
  c->add_option("--vertices", o.vertices, manikin_vertices_help())
      ->check(whole_number(1, INT32_MAX));
  c->add_option("--bone", o.bones,
                "ROLE=X,Y,Z: turn the manikin's bone onto this direction after the pose (Z up, "
                "facing -X, left -Y; repeatable)");
  c->add_flag("--no-normals", o.no_normals, "fixtures and models: let seat compute the normals");
  c->add_option("--model", o.model, "a rigged body: glTF, GLB, FBX or DAE (through assimp)");
  c->add_option("--model-roles", o.model_roles,
                "--model bone names: auto, cmu, makehuman, mixamo, seat (role names)")
      ->check(CLI::IsMember({"auto", "cmu", "makehuman", "mixamo", "seat"}));
}

bool check(seat_status_t status, seat_context_t* ctx, const std::string& what) {
  if (status == SEAT_OK) return true;
  std::fprintf(stderr, "seat: %s: %s: %s\n", what.c_str(), seat_status_string(status),
               seat_context_last_error(ctx));
  return false;
}

int32_t pose_from_text(const std::string& text) {
  for (int32_t p = 0; seat_pose_name(p) != nullptr; ++p) {
    if (text == seat_pose_name(p) || text == std::to_string(p)) return p;
  }
  return -1;
}

int fixture_paths(const BodySourceOptions& o, std::vector<std::string>* paths) {
  *paths = o.paths;
  if (o.input.empty()) return 0;
  if (!o.skel.empty() && read_fixture_stem(o.skel) != read_fixture_stem(o.input)) {
    std::fprintf(
        stderr, "seat: --input and --skel must name the same fixture (NAME.obj, NAME.skel.json)\n");
    return 2;
  }
  paths->push_back(o.input);
  return 0;
}

bool make_fixture_body(seat_context_t* ctx, const BodySourceOptions& o, const std::string& path,
                       int repeat, MadeBody* out) {
  FixtureBody fixture;
  try {
    fixture = read_fixture(path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seat: %s\n", e.what());
    return false;
  }
  seat_body_desc_t desc = fixture.desc(!o.no_normals);
  desc.mass_kg = o.mass_kg;
  std::vector<double> times;
  for (int r = 0; r < std::max(1, repeat); ++r) {
    seat_body_t* body = nullptr;
    const auto t0 = Clock::now();
    const seat_status_t status = seat_body_create(ctx, &desc, &body);
    times.push_back(milliseconds(t0, Clock::now()));
    if (!check(status, ctx, fixture.name)) return false;
    out->body.reset(body);
  }
  out->name = fixture.name;
  out->description = "fixture " + path;
  out->joint_names = fixture.joint_names;
  out->create_ms = median(times);
  out->fixture_volume = fixture.volume_m3;
  return true;
}

int make_manikin_body(seat_context_t* ctx, const BodySourceOptions& o, MadeBody* out) {
  seat_manikin_params_t p;
  seat_manikin_params_init(&p);
  p.female = female_from_text(o.sex);
  p.stature_m = o.stature;
  if (o.mass_kg > 0) p.mass_kg = o.mass_kg;
  p.target_vertices = o.vertices;
  std::vector<double> directions;
  if (!o.bvh.empty()) {
    if (!aim_at_bvh_frame(o, directions, p)) return 1;
    out->name = o.bvh.substr(o.bvh.find_last_of('/') + 1) + ":" + std::to_string(o.frame);
    out->description = "seat manikin in frame " + std::to_string(o.frame) + " of " + o.bvh;
  } else {
    p.pose = pose_from_text(o.pose);
    if (p.pose < 0) {
      std::fprintf(stderr, "seat: unknown pose \"%s\" (seat body --list-poses)\n", o.pose.c_str());
      return 2;
    }
    out->name = o.pose;
    out->description = "seat manikin, pose " + o.pose;
  }
  if (!aim_named_bones(o.bones, directions, p)) return 2;
  char shape[96];
  std::snprintf(shape, sizeof shape, ", sex %s, stature %g m", o.sex.c_str(), o.stature);
  out->description += shape;
  seat_body_t* body = nullptr;
  const auto t0 = Clock::now();
  const bool ok = check(seat_manikin_create(ctx, &p, &body), ctx, out->name);
  out->create_ms = milliseconds(t0, Clock::now());
  if (!ok) return 1;
  out->body.reset(body);
  return 0;
}

int make_model_body(seat_context_t* ctx, const BodySourceOptions& o, MadeBody* out) {
  ModelBody model;
  try {
    model = read_model(o.model, o.model_roles);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seat: %s\n", e.what());
    return 1;
  }
  for (const std::string& note : model.notes)
    std::fprintf(stderr, "seat: note: %s\n", note.c_str());
  seat_body_desc_t desc = model.desc(!o.no_normals);
  desc.mass_kg = o.mass_kg;
  seat_body_t* body = nullptr;
  const auto t0 = Clock::now();
  const bool ok = check(seat_body_create(ctx, &desc, &body), ctx, model.name);
  out->create_ms = milliseconds(t0, Clock::now());
  if (!ok) return 1;
  out->name = model.name;
  out->body.reset(body);
  out->frame = {desc.units_per_metre, desc.up_axis, desc.forward_axis};
  out->joint_names = model.joint_names;
  out->description = "model " + o.model + " (bones named by the " + model.role_table + " table)";
  return 0;
}

int make_one_body(seat_context_t* ctx, const BodySourceOptions& o, const std::string& command,
                  MadeBody* out) {
  std::vector<std::string> paths;
  if (const int status = fixture_paths(o, &paths)) return status;
  const int sources = (paths.empty() ? 0 : 1) + (o.model.empty() ? 0 : 1) + (o.bvh.empty() ? 0 : 1);
  if (sources > 1) {
    std::fprintf(stderr, "seat: %s: give one of a fixture, --model or --bvh\n", command.c_str());
    return 2;
  }
  if (paths.size() > 1) {
    std::fprintf(stderr, "seat: %s takes one body (seat bench-%s takes several)\n", command.c_str(),
                 command.c_str());
    return 2;
  }
  if (!o.model.empty()) return make_model_body(ctx, o, out);
  if (paths.empty()) return make_manikin_body(ctx, o, out);
  return make_fixture_body(ctx, o, paths[0], 1, out) ? 0 : 1;
}

std::vector<std::string> fixtures_in(const std::string& dir, bool with_rest) {
  std::vector<std::string> out;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    const std::filesystem::path& p = entry.path();
    if (p.extension() != ".obj") continue;
    const std::string stem = p.stem().string();
    const bool rest = stem.size() >= 5 && stem.compare(stem.size() - 5, 5, "_rest") == 0;
    if (rest && !with_rest) continue;
    out.push_back(p.string());
  }
  if (error)
    std::fprintf(stderr, "seat: cannot list %s: %s\n", dir.c_str(), error.message().c_str());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace seat_app
