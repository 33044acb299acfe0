// What the apps read back from a seat body through the C ABI, and the files
// they write from it: the fixture format of shared/data/README.md section 7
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
  std::vector<int32_t> influence_joints;   // V x influences
  std::vector<double> influence_weights;   // V x influences
  seat_body_stats_t stats{};
};

// Copies everything out of a body (in the body's own units and axes).
BodyArrays read_body(const seat_body_t* body);

// Writes STEM.obj and STEM.skel.json. Returns false and sets *error on failure.
bool write_fixture(const std::string& stem, const std::string& name, const BodyArrays& body,
                   std::string* error);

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
bool write_coloured_ply(const std::string& path, const BodyArrays& body, const std::vector<uint8_t>& rgb,
                        const std::string& comment, const PlyScalar* scalar, std::string* error);

// Front and side views with the skeleton in red.
bool write_picture(const std::string& path, const std::string& title, const BodyArrays& body,
                   std::string* error);

}  // namespace seat_app
