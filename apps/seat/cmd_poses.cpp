// seat poses: render every pose of the library for the default (or given)
// manikin into DIR/NAME.png: the pictures of docs/poses.md.
#include <cstdio>
#include <memory>
#include <string>

#include "body_io.h"
#include "commands.h"
#include "option_checks.h"
#include "seat.h"

namespace seat_app {
namespace {

struct PosesOptions {
  std::string out_dir = "docs/poses";
  double female = 0, stature = SEAT_MANIKIN_STATURE_DEFAULT_M, mass = SEAT_MANIKIN_MASS_DEFAULT_KG;
  int vertices = SEAT_MANIKIN_VERTICES_DEFAULT;
};

int run_poses(const PosesOptions& o) {
  seat_context_t* ctx = nullptr;
  if (seat_context_create(nullptr, &ctx) != SEAT_OK) return 2;
  int failures = 0;
  for (int32_t pose = 0; seat_pose_name(pose) != nullptr; ++pose) {
    seat_manikin_params_t p;
    seat_manikin_params_init(&p);
    p.pose = pose;
    p.female = o.female;
    p.stature_m = o.stature;
    p.mass_kg = o.mass;
    p.target_vertices = o.vertices;
    seat_body_t* body = nullptr;
    const seat_status_t status = seat_manikin_create(ctx, &p, &body);
    if (status != SEAT_OK) {
      std::fprintf(stderr, "seat: %s: %s: %s\n", seat_pose_name(pose), seat_status_string(status),
                   seat_context_last_error(ctx));
      ++failures;
      continue;
    }
    const BodyArrays b = read_body(body);
    seat_body_destroy(body);
    std::string error;
    const std::string path = o.out_dir + "/" + seat_pose_name(pose) + ".png";
    if (!write_picture(path, seat_pose_name(pose), b, &error)) {
      std::fprintf(stderr, "seat: %s\n", error.c_str());
      ++failures;
      continue;
    }
    std::printf("%-30s %6llu vertices  height %.3f m  -> %s\n", seat_pose_name(pose),
                (unsigned long long)b.stats.vertex_count, b.stats.height, path.c_str());
  }
  seat_context_destroy(ctx);
  return failures ? 1 : 0;
}

}  // namespace

void add_poses_command(CLI::App& app) {
  auto o = std::make_shared<PosesOptions>();
  CLI::App* c = app.add_subcommand("poses", "render every pose of the library to PNG");
  c->add_option("--out", o->out_dir, "folder for NAME.png (default docs/poses)");
  c->add_option("--female", o->female, "0 = male .. 1 = female")->check(finite_number(0, 1));
  c->add_option("--stature", o->stature, "standing height in metres")
      ->check(finite_number(0, 1e3, true));
  c->add_option("--mass", o->mass, "mass in kg")->check(finite_number(0, 1e6, true));
  c->add_option("--vertices", o->vertices, "target vertex count")
      ->check(whole_number(1, INT32_MAX));
  c->callback([o] { throw CLI::RuntimeError(run_poses(*o)); });
}

}  // namespace seat_app
