// seat pose-check REST POSED...: poses the rest fixture with each posed
// fixture's world joint rotations through seat_body_pose and reports how far
// the result lies from the posed fixture's OBJ (docs/fixture_format.md
// says its own skinning reproduces the OBJ to about 2 micrometres).
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "fixture_reader.h"
#include "option_checks.h"
#include "seat.h"

namespace seat_app {
namespace {

struct PoseCheckOptions {
  std::string rest;
  std::vector<std::string> posed;
  double tolerance = 1e-5;  // metres
};

seat_body_t* create(seat_context_t* ctx, const FixtureBody& f) {
  const seat_body_desc_t desc = f.desc(false);
  seat_body_t* body = nullptr;
  const seat_status_t status = seat_body_create(ctx, &desc, &body);
  if (status != SEAT_OK) {
    std::fprintf(stderr, "seat: %s: %s: %s\n", f.name.c_str(), seat_status_string(status),
                 seat_context_last_error(ctx));
  }
  return body;
}

// Largest distance between the posed body's vertices and the fixture's.
double deviation(seat_context_t* ctx, const seat_body_t* rest, const FixtureBody& rest_f,
                 const FixtureBody& posed) {
  seat_pose_t pose;
  seat_pose_init(&pose);
  pose.rotations = {posed.rotations.data(), posed.parents.size(), 0, SEAT_SCALAR_F64, 9};
  pose.space = SEAT_ROTATION_WORLD;
  for (int c = 0; c < 3; ++c) pose.root_translation[c] = posed.heads[c] - rest_f.heads[c];
  seat_body_t* out = nullptr;
  const seat_status_t status = seat_body_pose(ctx, rest, &pose, &out);
  if (status != SEAT_OK) {
    std::fprintf(stderr, "seat: %s: %s: %s\n", posed.name.c_str(), seat_status_string(status),
                 seat_context_last_error(ctx));
    return INFINITY;
  }
  std::vector<double> p(posed.positions.size());
  uint64_t n = 0;
  seat_body_copy_positions(out, p.data(), p.size(), &n);
  seat_body_destroy(out);
  double worst = 0;
  for (size_t v = 0; v + 2 < p.size(); v += 3) {
    const double dx = p[v] - posed.positions[v], dy = p[v + 1] - posed.positions[v + 1];
    const double dz = p[v + 2] - posed.positions[v + 2];
    worst = std::max(worst, std::sqrt(dx * dx + dy * dy + dz * dz));
  }
  return worst;
}

int run_pose_check(const PoseCheckOptions& o) {
  seat_context_t* ctx = nullptr;
  if (seat_context_create(nullptr, &ctx) != SEAT_OK) return 2;
  int failures = 0;
  try {
    const FixtureBody rest_f = read_fixture(o.rest);
    seat_body_t* rest = create(ctx, rest_f);
    if (!rest) throw std::runtime_error("the rest body was rejected");
    for (const std::string& path : o.posed) {
      const FixtureBody posed = read_fixture(path);
      if (posed.rotations.size() != 9 * posed.parents.size()) {
        throw std::runtime_error(path + ": no joint rotations");
      }
      const double d = deviation(ctx, rest, rest_f, posed);
      const bool ok = d <= o.tolerance;
      std::printf("%-26s largest vertex deviation %.3g m %s\n", posed.name.c_str(), d,
                  ok ? "ok" : "TOO LARGE");
      failures += ok ? 0 : 1;
    }
    seat_body_destroy(rest);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seat: %s\n", e.what());
    ++failures;
  }
  seat_context_destroy(ctx);
  return failures ? 1 : 0;
}

}  // namespace

void add_pose_check_command(CLI::App& app) {
  auto o = std::make_shared<PoseCheckOptions>();
  CLI::App* c =
      app.add_subcommand("pose-check", "pose a rest fixture like posed fixtures and compare");
  c->add_option("rest", o->rest, "the rest fixture (BODY_rest)")->required();
  c->add_option("posed", o->posed, "posed fixtures of the same body")->required();
  c->add_option("--tolerance", o->tolerance, "largest allowed deviation in metres (default 1e-5)")
      ->check(finite_number(0, 1, true));
  c->callback([o] { throw CLI::RuntimeError(run_pose_check(*o)); });
}

}  // namespace seat_app
