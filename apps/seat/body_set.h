// The bodies a benchmark runs over, listed before any is made (so a progress
// bar knows the total): the pose library in one or more manikin shapes, every
// fixture of a folder, and every frame of every BVH clip of a folder.
// `seat bench-generate` and `seat bench` share these options and this order.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "body_source.h"
#include "seat.h"

namespace seat_app {

struct BodySetOptions {
  std::string fixtures_dir, bvh_dir, data_dir;
  bool no_poses = false;
  int vertices = SEAT_MANIKIN_VERTICES_DEFAULT;
};

// Registers --fixtures DIR, --bvh-dir DIR, --data DIR (DIR/fixtures and
// DIR/cmu_bvh, the layout of the development data), --no-poses and --vertices.
void add_body_set_options(CLI::App* command, BodySetOptions& o);

struct ManikinShape {
  std::string label;  // "m1.75/75"; "" for the manikin's defaults
  std::string sex = "male";
  double stature_m = SEAT_MANIKIN_STATURE_DEFAULT_M, mass_kg = 0;  // mass 0: the manikin's default
};

// The manikin's defaults, unlabelled (bench-generate's one shape).
ManikinShape default_shape();

// The five shapes of tests/test_generate.c (kShapes): m1.75/75, f1.62/62,
// m1.95/100, f1.50/48, m1.70/110.
std::vector<ManikinShape> test_shapes();

struct BodySpec {
  enum class Kind { kManikin, kFixture, kUnreadable };
  Kind kind = Kind::kManikin;
  std::string name;   // the pose, the fixture's NAME, CLIP.bvh:FRAME, or an unreadable clip's path
  std::string shape;  // the manikin shape's label; "" for fixtures
  BodySourceOptions source;  // the manikin's pose or BVH frame and shape
  std::string path;          // the fixture's OBJ
};

// Every body the options name, shape by shape: the poses, then the fixtures
// (the standing NAME_rest ones included), then the clips' frames. A clip that
// cannot be read is one kUnreadable entry (its problem printed).
std::vector<BodySpec> list_bodies(const BodySetOptions& o, const std::vector<ManikinShape>& shapes);

// The set every real sitting frame must seat (docs/template.md, "Every real
// frame"): every posed fixture of DIR/fixtures (the NAME_rest ones left
// out), every frame of every clip of DIR/cmu_bvh in the five test shapes
// (make_listed_body tells the calibration T-poses apart), and the library
// poses in the five test shapes but standing and half_standing_wall.
std::vector<BodySpec> list_sitting_set(const std::string& data_dir, int vertices);

// A clip frame whose thighs hang within 35 degrees of vertical stands: the
// calibration T-pose of a clip, not a sitting frame.
bool standing_frame(const seat_body_t* body);

// Makes one listed body. False (the problem printed) when it cannot be made.
bool make_listed_body(seat_context_t* ctx, const BodySpec& spec, MadeBody* out);

}  // namespace seat_app
