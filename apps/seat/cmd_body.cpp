// seat body: make or load a body and print its statistics.
//   seat body [--sex S] [--stature M] [--mass KG] [--pose NAME] [--vertices N]
//             the built-in manikin;
//   seat body --bvh CLIP --frame N     the manikin in a motion-capture frame;
//   seat body --input NAME.obj --skel NAME.skel.json, or seat body FIXTURE...
//             bodies in the fixture format, through the public ABI;
//   seat body --list-poses             the pose library.
//   seat body --model FILE             a rigged glTF/GLB/FBX/DAE body (assimp).
// -o OUT.obj writes OUT.obj, OUT.ply (role colours) and OUT.skel.json;
// --gltf OUT.gltf a rigged glTF; --png a picture; --json machine-readable statistics.
// The body options themselves live in body_source.cpp (shared with seat pressure).
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "body_io.h"
#include "body_source.h"
#include "commands.h"
#include "gltf_writer.h"
#include "seat.h"

namespace seat_app {
namespace {

struct BodyOptions {
  BodySourceOptions source;
  std::string out, png, gltf;
  bool json = false, list_poses = false, check_volume = false;
  int repeat = 1;
};

struct BodyRow {
  std::string name;
  seat_body_stats_t stats{};
  double create_ms = 0;
  double fixture_volume = 0;
};

void print_table(const std::vector<BodyRow>& rows) {
  std::printf("%-26s %7s %7s %4s %7s %9s %9s %7s %7s %9s\n", "body", "verts", "tris", "degn",
              "height", "volume", "fixture", "mass", "pelvis", "create_ms");
  for (const BodyRow& r : rows) {
    std::printf("%-26s %7llu %7llu %4llu %7.3f %9.5f %9.5f %7.2f %7llu %9.3f\n", r.name.c_str(),
                (unsigned long long)r.stats.vertex_count,
                (unsigned long long)r.stats.triangle_count,
                (unsigned long long)r.stats.degenerate_triangle_count, r.stats.height,
                r.stats.volume, r.fixture_volume, r.stats.mass_kg,
                (unsigned long long)r.stats.role_vertex_count[SEAT_ROLE_PELVIS], r.create_ms);
  }
}

void print_json(const std::vector<BodyRow>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const BodyRow& r : rows) {
    const seat_body_stats_t& s = r.stats;
    nlohmann::json roles;
    for (int32_t role = 0; seat_role_name(role); ++role)
      roles[seat_role_name(role)] = s.role_vertex_count[role];
    out.push_back(
        {{"name", r.name},
         {"vertices", s.vertex_count},
         {"triangles", s.triangle_count},
         {"degenerate_triangles", s.degenerate_triangle_count},
         {"inward_normals", s.inward_normal_count},
         {"joints", s.joint_count},
         {"height", s.height},
         {"size", s.size},
         {"surface_area", s.surface_area},
         {"volume", s.volume},
         {"fixture_volume_m3", r.fixture_volume},
         {"mass_kg", s.mass_kg},
         {"centre_of_mass", {s.centre_of_mass[0], s.centre_of_mass[1], s.centre_of_mass[2]}},
         {"bbox_min", {s.bbox_min[0], s.bbox_min[1], s.bbox_min[2]}},
         {"bbox_max", {s.bbox_max[0], s.bbox_max[1], s.bbox_max[2]}},
         {"max_influences", s.max_influences},
         {"role_vertex_count", roles},
         {"create_ms", r.create_ms}});
  }
  std::printf("%s\n", out.dump(2).c_str());
}

void report(const std::vector<BodyRow>& rows, bool json) {
  if (json) {
    print_json(rows);
  } else {
    print_table(rows);
  }
}

// The fixture's JSON states the enclosed volume of its OBJ; ours must agree.
bool volume_agrees(const BodyRow& row) {
  if (row.fixture_volume <= 0) return true;
  const double relative = std::abs(row.stats.volume - row.fixture_volume) / row.fixture_volume;
  if (relative <= 1e-4) return true;
  std::fprintf(stderr, "seat: %s: volume %.6g differs from the fixture's volume_m3 %.6g\n",
               row.name.c_str(), row.stats.volume, row.fixture_volume);
  return false;
}

int run_fixtures(const BodyOptions& o, const std::vector<std::string>& paths) {
  seat_context_t* ctx = nullptr;
  if (seat_context_create(nullptr, &ctx) != SEAT_OK) return 2;
  std::vector<BodyRow> rows;
  int failures = 0;
  for (const std::string& path : paths) {
    MadeBody made;
    if (!make_fixture_body(ctx, o.source, path, o.repeat, &made)) {
      ++failures;
      continue;
    }
    BodyRow row;
    row.name = made.name;
    row.stats.struct_size = sizeof row.stats;
    seat_body_stats(made.body.get(), &row.stats);
    row.create_ms = made.create_ms;
    row.fixture_volume = made.fixture_volume;
    if (o.check_volume && !volume_agrees(row)) ++failures;
    rows.push_back(row);
  }
  seat_context_destroy(ctx);
  report(rows, o.json);
  return failures ? 1 : 0;
}

bool write_outputs(const BodyOptions& o, const std::string& name, const BodyArrays& b) {
  std::string error;
  if (!o.out.empty()) {
    std::string stem = o.out;
    if (stem.size() > 4 && stem.compare(stem.size() - 4, 4, ".obj") == 0)
      stem.resize(stem.size() - 4);
    const std::string base = stem.substr(stem.find_last_of('/') + 1);
    if (!write_fixture(stem, base, b, &error) || !write_ply(stem + ".ply", b, &error)) {
      std::fprintf(stderr, "seat: %s\n", error.c_str());
      return false;
    }
  }
  if (!o.gltf.empty() && !write_gltf(o.gltf, name, b, &error)) {
    std::fprintf(stderr, "seat: %s\n", error.c_str());
    return false;
  }
  if (!o.png.empty() && !write_picture(o.png, name, b, &error)) {
    std::fprintf(stderr, "seat: %s\n", error.c_str());
    return false;
  }
  return true;
}

// The manikin or a --model body; its files are written in seat's frame.
int run_one(const BodyOptions& o) {
  seat_context_t* ctx = nullptr;
  if (seat_context_create(nullptr, &ctx) != SEAT_OK) return 2;
  MadeBody made;
  const int status = make_one_body(ctx, o.source, "body", &made);
  seat_context_destroy(ctx);
  if (status != 0) return status;
  BodyArrays b = read_body(made.body.get());
  const seat_body_stats_t stats_as_made = b.stats;
  body_to_seat_frame(made.frame, b);
  made.body.reset();
  BodyRow row;
  row.name = made.name;
  row.stats = stats_as_made;
  row.create_ms = made.create_ms;
  report({row}, o.json);
  return write_outputs(o, made.name, b) ? 0 : 1;
}

int run(const BodyOptions& o) {
  if (o.list_poses) {
    for (int32_t p = 0; seat_pose_name(p) != nullptr; ++p)
      std::printf("%2d %s\n", p, seat_pose_name(p));
    return 0;
  }
  std::vector<std::string> paths;
  if (const int status = fixture_paths(o.source, &paths)) return status;
  if (!paths.empty() && o.source.model.empty()) return run_fixtures(o, paths);
  return run_one(o);
}

}  // namespace

void add_body_command(CLI::App& app) {
  auto o = std::make_shared<BodyOptions>();  // owned by the callback, which the app keeps
  CLI::App* c = app.add_subcommand("body", "make or load a body and print its statistics");
  add_body_source_options(c, o->source);
  c->add_option("-o,--out", o->out, "write OUT.obj, OUT.ply (role colours) and OUT.skel.json");
  c->add_option("--png", o->png, "write a picture (front and left views)");
  c->add_option("--gltf", o->gltf, "write a rigged glTF 2.0 file (Mixamo bone names)");
  c->add_flag("--json", o->json, "print the statistics as JSON");
  c->add_flag("--list-poses", o->list_poses, "list the pose library");
  c->add_option("--repeat", o->repeat, "fixtures: time seat_body_create over N runs (median)")
      ->check(CLI::Range(1, 1000));
  c->add_flag(
      "--check-volume", o->check_volume,
      "fixtures: fail when a volume differs from the fixture's volume_m3 by more than 1e-4");
  c->callback([o] { throw CLI::RuntimeError(run(*o)); });
}

}  // namespace seat_app
