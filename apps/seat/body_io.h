// What the apps read back from a seat body through the C ABI, and the files
// they write from it: the fixture format of docs/fixture_format.md
// (NAME.obj + NAME.skel.json) and a PNG picture.
#pragma once

#include <string>
#include <vector>

#include "seat.h"

namespace seat_app {

struct BodyArrays {
  std::vector<double> positions, normals;  // V x 3
  std::vector<uint32_t> triangles;         // T x 3
  std::vector<seat_joint_t> joints;
  uint32_t influences = 0;
  std::vector<int32_t> influence_joints;  // V x influences
  std::vector<double> influence_weights;  // V x influences
  seat_body_stats_t stats{};
};

// Copies everything out of a body (in the body's own units and axes).
BodyArrays read_body(const seat_body_t* body);

// The units and axes a body was created in (seat_body_desc_t's fields; zero
// axes are the defaults), which its copy-outs come back in.
struct BodyFrame {
  double units_per_metre = 1;
  int32_t up_axis = SEAT_AXIS_DEFAULT, forward_axis = SEAT_AXIS_DEFAULT;
};

// Points (x, y, z triples) from `frame` into seat's frame: metres, Z up, the
// person facing -X, left at -Y, as the fixture format and the pictures want.
void points_to_seat_frame(const BodyFrame& frame, std::vector<double>& xyz);

// The whole body (positions, normals, joints, volume, extents) into seat's frame.
void body_to_seat_frame(const BodyFrame& frame, BodyArrays& body);

// What the fixture JSON says about where a body came from; zero for unknown
// (written as null).
struct FixtureSource {
  std::string description;  // "seat manikin: pose upright, ..." or the model file
  double stature_m = 0;     // standing height of the body's rest pose
  double rest_volume_m3 = 0;
  std::vector<std::string> joint_names;  // one a joint; empty: the role names
};

// Writes STEM.obj and STEM.skel.json in the fixture format of
// docs/fixture_format.md (the body must be in seat's frame; see
// body_to_seat_frame): 1-4 influences a vertex, largest first, 6 decimals
// summing to exactly 1. The joints carry no `rotation` (the ABI gives no rest
// pose to measure it from). Returns false and sets *error on failure.
bool write_fixture(const std::string& stem, const std::string& name, const BodyArrays& body,
                   std::string* error, const FixtureSource& source = FixtureSource());

// Writes an ASCII PLY with normals and a colour per vertex from the role of
// its dominant joint (the same palette in every file).
bool write_ply(const std::string& path, const BodyArrays& body, std::string* error);

// A float property per vertex appended to the PLY's vertex element.
struct PlyScalar {
  std::string name;
  const double* values = nullptr;  // V values
};

// write_ply with the caller's colours (V x 3) and header comment, and an
// optional scalar per vertex (nullptr for none).
bool write_coloured_ply(const std::string& path, const BodyArrays& body,
                        const std::vector<uint8_t>& rgb, const std::string& comment,
                        const PlyScalar* scalar, std::string* error);

// Front and side views with the skeleton in red.
bool write_picture(const std::string& path, const std::string& title, const BodyArrays& body,
                   std::string* error);

}  // namespace seat_app
