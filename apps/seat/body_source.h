// Where a command's body comes from: the built-in manikin (--sex, --stature,
// --mass, --pose, --vertices, --bone), the manikin in a BVH frame (--bvh, --frame),
// fixture bodies (--input/--skel or positional paths), or a rigged model read
// through assimp (--model, --model-roles). `seat body`, `seat pressure` and
// `seat generate` share these options, so all read bodies the same way.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "body_io.h"
#include "seat.h"

namespace seat_app {

struct BodySourceOptions {
  std::vector<std::string> paths;
  std::string input, skel;
  std::string bvh, role_table = "auto", role_map;
  int frame = 0;
  std::string sex = "male", pose = "upright";
  double stature = SEAT_MANIKIN_STATURE_DEFAULT_M, mass_kg = 0;
  int vertices = SEAT_MANIKIN_VERTICES_DEFAULT;
  bool no_normals = false;
  std::string model, model_roles = "auto";
  std::vector<std::string> bones;  // --bone ROLE=X,Y,Z: the manikin's bones aimed after the pose
};

// The help of --vertices, --stature and --mass, from seat.h's manikin ranges.
std::string manikin_vertices_help();
std::string manikin_stature_help();
std::string manikin_mass_help();

// Registers the options above on a subcommand; o must outlive the app.
void add_body_source_options(CLI::App* command, BodySourceOptions& o);

struct BodyDeleter {
  void operator()(seat_body_t* body) const { seat_body_destroy(body); }
};
using BodyHandle = std::unique_ptr<seat_body_t, BodyDeleter>;

struct MadeBody {
  std::string name;  // the pose, "CLIP.bvh:FRAME" or the fixture's name
  BodyHandle body;
  double create_ms = 0;                  // median over the repeats
  double fixture_volume = 0;             // as the fixture's JSON states it; 0 for the manikin
  BodyFrame frame;                       // the units and axes the body was created in
  std::vector<std::string> joint_names;  // a model's bone names; empty for the others
  std::string description;               // where the body came from, for files written about it
};

// The fixture files the options name (positional paths, then --input). Returns
// 0, or the exit status after printing why --input and --skel disagree.
int fixture_paths(const BodySourceOptions& o, std::vector<std::string>* paths);

// Reads a fixture and makes its body `repeat` times (for timing), keeping the
// last. False after printing the problem to stderr.
bool make_fixture_body(seat_context_t* ctx, const BodySourceOptions& o, const std::string& path,
                       int repeat, MadeBody* out);

// The manikin the options describe. Returns 0, or the exit status after
// printing the problem (2 for an unknown pose, 1 for a rejected body or clip).
int make_manikin_body(seat_context_t* ctx, const BodySourceOptions& o, MadeBody* out);

// The body of a rigged glTF/GLB/FBX/DAE file (--model). Returns 0, or 1 after
// printing why the file or its body was rejected.
int make_model_body(seat_context_t* ctx, const BodySourceOptions& o, MadeBody* out);

// The one body the options name: a model, one fixture, or the manikin.
// Returns 0, or the exit status after printing the problem (2 for options
// that contradict each other or name several bodies).
int make_one_body(seat_context_t* ctx, const BodySourceOptions& o, const std::string& command,
                  MadeBody* out);

// The fixtures (NAME.obj) of a folder, sorted; the standing NAME_rest bodies
// only when with_rest. Prints a folder it cannot list.
std::vector<std::string> fixtures_in(const std::string& dir, bool with_rest);

// Prints "seat: WHAT: STATUS: message" for a failed library call.
bool check(seat_status_t status, seat_context_t* ctx, const std::string& what);

// The pose number for a name or number of the pose library; -1 for neither.
int32_t pose_from_text(const std::string& text);

}  // namespace seat_app
