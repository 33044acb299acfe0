// Reads a BVH (Biovision hierarchy) motion-capture file and poses one frame
// as a skeleton with a canonical seat role per joint, in seat's internal frame
// (right-handed, metres, Z up, the person faces -X, left at -Y).
// Apps only: the core never parses files.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "seat.h"

namespace seat_app {

// Channel codes stored in BvhJoint::channels (one per CHANNELS name).
enum BvhChannel : int {
  kBvhXposition = 0,
  kBvhYposition = 1,
  kBvhZposition = 2,
  kBvhXrotation = 3,
  kBvhYrotation = 4,
  kBvhZrotation = 5
};

struct BvhJoint {
  std::string name;
  int parent = -1;  // index into BvhClip::joints; parents come first
  int32_t role = SEAT_ROLE_OTHER;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // as in the file (BVH units)
  std::vector<int> channels;                         // BvhChannel codes, file order
  bool end_site = false;
  Eigen::Vector3d end_offset = Eigen::Vector3d::Zero();  // End Site OFFSET if present
};

struct BvhClip {
  std::vector<BvhJoint> joints;  // file (depth-first) order
  int frame_count = 0;
  double frame_time = 0;
  // Per frame, all channel values in file order (joint by joint), degrees for
  // rotations, BVH units for positions. Every row has channel_count() values.
  std::vector<std::vector<double>> frames;

  int channel_count() const;
};

// Parses a BVH file. Throws std::runtime_error("file:line: what") on malformed
// input: unknown keywords, CHANNELS counts that do not match their names,
// duplicate joint names, a frame line with the wrong number of values, a
// number of frame lines other than "Frames:", or a token that is not a finite
// number where one is required.
// Lines are bounded (1 MiB a line, 1 GiB in all).
BvhClip read_bvh(const std::string& path);
// The same from a stream (the fuzz harness's way in); path names it in messages.
BvhClip read_bvh(std::istream& in, const std::string& path);

// Sets every joint's role from a built-in name table and an optional user map.
// table: "auto" (the built-in table that recognises the most joint names; an
// error if none does, unless a user map is given, or if two tie), "cmu"
// (cgspeed CMU conversions), "makehuman" (MakeHuman default and game_engine
// rigs), "mixamo" (with or without a "mixamorig:" prefix) or "none". Built-in
// names match case-insensitively, after dropping any "namespace:" prefix.
// user_map_path (may be empty): lines "JointName role_name" ('#' starts a
// comment); they override the table. An unknown role name, a joint the clip
// lacks or a joint listed twice is an error (file:line). Unmapped joints get
// SEAT_ROLE_OTHER.
void assign_roles(BvhClip& clip, const std::string& table, const std::string& user_map_path);

struct PosedJoint {
  std::string name;
  int parent;
  int32_t role;
  Eigen::Vector3d head, tail;  // metres, seat internal frame
};

// Forward kinematics of frame `frame` (0-based). Per joint: T(OFFSET +
// position channels) * R1 * R2 * R3 with the rotation channels in file order,
// degrees, about the joint's own (rotated) axes. head = the joint's world
// position; tail = the position of its first child (for trunk roles: the first
// child leading to the head role), skipping children that sit on the joint
// (zero offset), else the End Site, else head. The result is in metres in
// seat's frame: (x, y, z) = s * (-z, -x, y) of the BVH (Y up, facing +Z),
// turned about Z so the horizontal right->left hip axis (thigh_r head ->
// thigh_l head) points to -Y, and shifted so the hip-joint centre (midpoint
// of the thigh heads) is at x = y = 0; z (height above the BVH floor) is kept.
// Needs thigh_l and thigh_r roles (call assign_roles first). When
// yaw_removed_deg is given it receives the heading that was removed (degrees
// about the vertical, + = the subject had turned towards its left; the result
// is the capture turned by -yaw about +Z). Throws std::runtime_error.
std::vector<PosedJoint> pose_frame(const BvhClip& clip, int frame, double metres_per_unit,
                                   double* yaw_removed_deg = nullptr);

// 1 cgspeed CMU unit = 1/0.45 inch (docs/fixture_format.md, "BVH clips").
constexpr double kCgspeedMetresPerUnit = 0.0254 / 0.45;

// A default metres_per_unit: kCgspeedMetresPerUnit for cgspeed CMU skeletons
// (recognised by their joint names and a plausible size), otherwise the
// common unit (m, dm, cm, mm, inch, cgspeed) that makes the rest skeleton's
// largest extent closest to a human's (about 1.6 m).
double guess_metres_per_unit(const BvhClip& clip);

// ---- role tables (bvh_role_maps.cpp) ---------------------------------------

// The built-in table names, in the order "auto" tries them.
const std::vector<std::string>& builtin_role_tables();

// The role a built-in table gives a joint name, or -1 when the table does not
// know the name (or the table does not exist). Besides the tables above,
// "seat" reads names that are role names ("thigh_l"); "auto" never picks it
// for a BVH clip.
int32_t builtin_role(const std::string& table, const std::string& joint_name);

// "thigh_l" -> SEAT_ROLE_THIGH_L; -1 for an unknown name. Same spelling as
// seat_role_name() and the fixture format.
int32_t role_from_text(const std::string& text);

// SEAT_ROLE_THIGH_L -> "thigh_l"; nullptr for a value that is not a role.
const char* role_text(int32_t role);

}  // namespace seat_app
