// Reads a posed body in the fixture format of docs/fixture_format.md
// (NAME.obj + NAME.skel.json) into plain arrays ready for seat_body_desc_t.
// Apps only: the core never parses files.
#pragma once

#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "seat.h"

namespace seat_app {

struct FixtureBody {
  std::string name;
  std::vector<double> positions;    // V x 3
  std::vector<double> normals;      // V x 3 (the OBJ's vn)
  std::vector<uint32_t> triangles;  // T x 3, 0-based
  static constexpr int kInfluences = 4;
  std::vector<float> weights;          // V x 4, zero-padded
  std::vector<int32_t> weight_joints;  // V x 4, -1-padded
  std::vector<int32_t> parents, roles;
  std::vector<double> heads, tails;  // J x 3
  std::vector<double> rotations;     // J x 9, row-major: rest -> pose world rotation
  std::vector<std::string> joint_names;
  double mass_kg_estimate = 0;
  double volume_m3 = 0;  // as the JSON states it, for cross-checks

  // A desc pointing into this object (valid while it lives and is unchanged).
  seat_body_desc_t desc(bool with_normals) const;
};

// stem is the path without extension ("…/fixtures/male_rest"), or the path of
// either file. Throws std::runtime_error with file and line on bad input:
// besides the syntax, an OBJ other than the one its JSON describes (its
// name, vertex and triangle counts; units "m"), an empty or garbage OBJ
// ("X.obj has no vertices"), a line longer than 4 KiB, a JSON over 1 GiB.
FixtureBody read_fixture(const std::string& path);

// The same from two streams (the fuzz harness's way in); the names are the
// files', for the messages and the obj-name check.
void parse_fixture(std::istream& json, const std::string& json_file, std::istream& obj,
                   const std::string& obj_file, FixtureBody& body);

// A seat_array_t over count rows of a host array (packed; data NULL when
// count is 0), as the body readers hand their arrays to seat_body_create.
seat_array_t seat_array_view(const void* data, size_t count, int32_t type, int32_t components);

// The stem of a fixture path ("…/NAME" for NAME.obj or NAME.skel.json).
std::string read_fixture_stem(const std::string& path);

}  // namespace seat_app
