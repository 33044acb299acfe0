// Reads a rigged body from a glTF, GLB, FBX or DAE file through assimp, posed
// as the file's node transforms pose it (the bind pose when they are the bind
// pose), into plain arrays ready for seat_body_desc_t. Apps only: the core
// never parses files.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "seat.h"

namespace seat_app {

struct ModelBody {
  std::string name;                       // the file name without folder and extension
  std::string role_table;                 // the table that named the bones
  std::vector<double> positions;          // V x 3, the file's units and axes
  std::vector<double> normals;            // V x 3; empty when the file has none
  std::vector<uint32_t> triangles;        // T x 3
  int influences = 0;                     // columns of the two arrays below
  std::vector<int32_t> influence_joints;  // V x influences, -1-padded
  std::vector<double> influence_weights;  // V x influences, 0-padded
  std::vector<std::string> joint_names;
  std::vector<int32_t> parents, roles;
  std::vector<double> heads, tails;  // J x 3
  double units_per_metre = 1;
  int32_t up_axis = SEAT_AXIS_POS_Y, forward_axis = SEAT_AXIS_POS_Z;
  std::vector<std::string> notes;  // guesses the reader made (units), for the user

  // A desc pointing into this object (valid while it lives and is unchanged).
  seat_body_desc_t desc(bool with_normals) const;
};

// All meshes merged (vertices at the same position welded, so UV seams do not
// open the skin), skinned by the bones' offset matrices and the nodes' global
// transforms; joints are the bone nodes and their unweighted ancestors up to
// the armature, with heads at the nodes and tails at a child node (an
// unweighted end node such as HeadTop_End becomes its parent's tail). Roles
// come from role_table: "auto" (the table that names the most bones), "cmu",
// "makehuman", "mixamo" or "seat". Units and axes: glTF and DAE (assimp
// converts DAE) are metres, Y up, facing +Z; FBX is converted to metres and
// its UpAxis/FrontAxis metadata read. A size that no human has in those units
// is read in the common unit that fits (noted in `notes`). Throws
// std::runtime_error naming the file: unreadable, no skinned mesh, or a
// required role (pelvis, a spine, both thighs, shins and feet) without a bone.
ModelBody read_model(const std::string& path, const std::string& role_table);

}  // namespace seat_app
