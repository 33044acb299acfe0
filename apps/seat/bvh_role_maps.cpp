// Built-in joint name -> seat role tables for common BVH skeletons.
// Left/right follow the person's anatomical side, which is what every one of
// these rigs means by Left/L/.L/_l.
#include <algorithm>
#include <cctype>
#include <cstring>
#include <string>
#include <vector>

#include "bvh.h"

namespace seat_app {
namespace {

// Lower-case patterns; '*' matches any run of characters.
struct RoleRule {
  const char* pattern;
  int32_t role;
};

// cgspeed CMU conversion (docs/fixture_format.md).
// The zero-length hip connectors belong to the pelvis, the finger and thumb
// joints to the hand. LeftHandFinger1 is MakeHuman cmu_mb's name for
// LeftHandIndex1.
const RoleRule kCmuRules[] = {
    {"hips", SEAT_ROLE_PELVIS},
    {"lhipjoint", SEAT_ROLE_PELVIS},
    {"rhipjoint", SEAT_ROLE_PELVIS},
    {"lowerback", SEAT_ROLE_SPINE_LOWER},
    {"spine", SEAT_ROLE_SPINE_MIDDLE},
    {"spine1", SEAT_ROLE_SPINE_UPPER},
    {"neck", SEAT_ROLE_NECK},
    {"neck1", SEAT_ROLE_NECK},
    {"head", SEAT_ROLE_HEAD},
    {"leftshoulder", SEAT_ROLE_CLAVICLE_L},
    {"rightshoulder", SEAT_ROLE_CLAVICLE_R},
    {"leftarm", SEAT_ROLE_UPPER_ARM_L},
    {"rightarm", SEAT_ROLE_UPPER_ARM_R},
    {"leftforearm", SEAT_ROLE_FOREARM_L},
    {"rightforearm", SEAT_ROLE_FOREARM_R},
    {"lefthand", SEAT_ROLE_HAND_L},
    {"righthand", SEAT_ROLE_HAND_R},
    {"leftfingerbase", SEAT_ROLE_HAND_L},
    {"rightfingerbase", SEAT_ROLE_HAND_R},
    {"lefthandindex1", SEAT_ROLE_HAND_L},
    {"righthandindex1", SEAT_ROLE_HAND_R},
    {"lefthandfinger1", SEAT_ROLE_HAND_L},
    {"righthandfinger1", SEAT_ROLE_HAND_R},
    {"lthumb", SEAT_ROLE_HAND_L},
    {"rthumb", SEAT_ROLE_HAND_R},
    {"leftupleg", SEAT_ROLE_THIGH_L},
    {"rightupleg", SEAT_ROLE_THIGH_R},
    {"leftleg", SEAT_ROLE_SHIN_L},
    {"rightleg", SEAT_ROLE_SHIN_R},
    {"leftfoot", SEAT_ROLE_FOOT_L},
    {"rightfoot", SEAT_ROLE_FOOT_R},
    {"lefttoebase", SEAT_ROLE_TOES_L},
    {"righttoebase", SEAT_ROLE_TOES_R},
};

// MakeHuman default rig (default.mhskel, 163 bones, ".L"/".R") as in README
// section 5, and the game_engine rig (UE-style "_l"/"_r"). The face, eye,
// jaw and tongue bones all hang below `head` and move with it. game_engine
// has three spine bones; they take the three spine roles in order so each
// role has a joint (spine_02 covers MakeHuman spine03, which the default-rig
// rows call lower, but the game rig has no other middle bone).
const RoleRule kMakeHumanRules[] = {
    // default rig: trunk
    {"root", SEAT_ROLE_PELVIS},
    {"spine05", SEAT_ROLE_PELVIS},
    {"pelvis.l", SEAT_ROLE_PELVIS},
    {"pelvis.r", SEAT_ROLE_PELVIS},
    {"spine04", SEAT_ROLE_SPINE_LOWER},
    {"spine03", SEAT_ROLE_SPINE_LOWER},
    {"spine02", SEAT_ROLE_SPINE_MIDDLE},
    {"breast.l", SEAT_ROLE_SPINE_MIDDLE},
    {"breast.r", SEAT_ROLE_SPINE_MIDDLE},
    {"spine01", SEAT_ROLE_SPINE_UPPER},
    {"neck0*", SEAT_ROLE_NECK},
    {"head", SEAT_ROLE_HEAD},
    {"jaw", SEAT_ROLE_HEAD},
    {"eye.*", SEAT_ROLE_HEAD},
    {"special0*", SEAT_ROLE_HEAD},
    {"levator0*", SEAT_ROLE_HEAD},
    {"oculi0*", SEAT_ROLE_HEAD},
    {"orbicularis0*", SEAT_ROLE_HEAD},
    {"oris0*", SEAT_ROLE_HEAD},
    {"risorius0*", SEAT_ROLE_HEAD},
    {"temporalis0*", SEAT_ROLE_HEAD},
    {"tongue0*", SEAT_ROLE_HEAD},
    // default rig: limbs
    {"clavicle.l", SEAT_ROLE_CLAVICLE_L},
    {"clavicle.r", SEAT_ROLE_CLAVICLE_R},
    {"shoulder01.l", SEAT_ROLE_CLAVICLE_L},
    {"shoulder01.r", SEAT_ROLE_CLAVICLE_R},
    {"upperarm0*.l", SEAT_ROLE_UPPER_ARM_L},
    {"upperarm0*.r", SEAT_ROLE_UPPER_ARM_R},
    {"lowerarm0*.l", SEAT_ROLE_FOREARM_L},
    {"lowerarm0*.r", SEAT_ROLE_FOREARM_R},
    {"wrist.l", SEAT_ROLE_HAND_L},
    {"wrist.r", SEAT_ROLE_HAND_R},
    {"metacarpal*.l", SEAT_ROLE_HAND_L},
    {"metacarpal*.r", SEAT_ROLE_HAND_R},
    {"finger*.l", SEAT_ROLE_HAND_L},
    {"finger*.r", SEAT_ROLE_HAND_R},
    {"upperleg0*.l", SEAT_ROLE_THIGH_L},
    {"upperleg0*.r", SEAT_ROLE_THIGH_R},
    {"lowerleg0*.l", SEAT_ROLE_SHIN_L},
    {"lowerleg0*.r", SEAT_ROLE_SHIN_R},
    {"foot.l", SEAT_ROLE_FOOT_L},
    {"foot.r", SEAT_ROLE_FOOT_R},
    {"toe*.l", SEAT_ROLE_TOES_L},
    {"toe*.r", SEAT_ROLE_TOES_R},
    // game_engine rig
    {"pelvis", SEAT_ROLE_PELVIS},
    {"spine_01", SEAT_ROLE_SPINE_LOWER},
    {"spine_02", SEAT_ROLE_SPINE_MIDDLE},
    {"spine_03", SEAT_ROLE_SPINE_UPPER},
    {"neck_01", SEAT_ROLE_NECK},
    {"clavicle_l", SEAT_ROLE_CLAVICLE_L},
    {"clavicle_r", SEAT_ROLE_CLAVICLE_R},
    {"upperarm_l", SEAT_ROLE_UPPER_ARM_L},
    {"upperarm_r", SEAT_ROLE_UPPER_ARM_R},
    {"lowerarm_l", SEAT_ROLE_FOREARM_L},
    {"lowerarm_r", SEAT_ROLE_FOREARM_R},
    {"hand_l", SEAT_ROLE_HAND_L},
    {"hand_r", SEAT_ROLE_HAND_R},
    {"thumb_0*_l", SEAT_ROLE_HAND_L},
    {"thumb_0*_r", SEAT_ROLE_HAND_R},
    {"index_0*_l", SEAT_ROLE_HAND_L},
    {"index_0*_r", SEAT_ROLE_HAND_R},
    {"middle_0*_l", SEAT_ROLE_HAND_L},
    {"middle_0*_r", SEAT_ROLE_HAND_R},
    {"ring_0*_l", SEAT_ROLE_HAND_L},
    {"ring_0*_r", SEAT_ROLE_HAND_R},
    {"pinky_0*_l", SEAT_ROLE_HAND_L},
    {"pinky_0*_r", SEAT_ROLE_HAND_R},
    {"thigh_l", SEAT_ROLE_THIGH_L},
    {"thigh_r", SEAT_ROLE_THIGH_R},
    {"calf_l", SEAT_ROLE_SHIN_L},
    {"calf_r", SEAT_ROLE_SHIN_R},
    {"foot_l", SEAT_ROLE_FOOT_L},
    {"foot_r", SEAT_ROLE_FOOT_R},
    {"ball_l", SEAT_ROLE_TOES_L},
    {"ball_r", SEAT_ROLE_TOES_R},
};

// Mixamo (after the "mixamorig:" prefix is dropped). Its spine has three
// bones above the hips, so they take the three spine roles in order; the
// finger joints (LeftHandThumb1, LeftHandIndex4, ...) belong to the hand.
const RoleRule kMixamoRules[] = {
    {"hips", SEAT_ROLE_PELVIS},
    {"spine", SEAT_ROLE_SPINE_LOWER},
    {"spine1", SEAT_ROLE_SPINE_MIDDLE},
    {"spine2", SEAT_ROLE_SPINE_UPPER},
    {"neck", SEAT_ROLE_NECK},
    {"head", SEAT_ROLE_HEAD},
    {"headtop_end", SEAT_ROLE_HEAD},
    {"lefteye", SEAT_ROLE_HEAD},
    {"righteye", SEAT_ROLE_HEAD},
    {"leftshoulder", SEAT_ROLE_CLAVICLE_L},
    {"rightshoulder", SEAT_ROLE_CLAVICLE_R},
    {"leftarm", SEAT_ROLE_UPPER_ARM_L},
    {"rightarm", SEAT_ROLE_UPPER_ARM_R},
    {"leftforearm", SEAT_ROLE_FOREARM_L},
    {"rightforearm", SEAT_ROLE_FOREARM_R},
    {"lefthand*", SEAT_ROLE_HAND_L},
    {"righthand*", SEAT_ROLE_HAND_R},
    {"leftupleg", SEAT_ROLE_THIGH_L},
    {"rightupleg", SEAT_ROLE_THIGH_R},
    {"leftleg", SEAT_ROLE_SHIN_L},
    {"rightleg", SEAT_ROLE_SHIN_R},
    {"leftfoot", SEAT_ROLE_FOOT_L},
    {"rightfoot", SEAT_ROLE_FOOT_R},
    {"lefttoebase", SEAT_ROLE_TOES_L},
    {"righttoebase", SEAT_ROLE_TOES_R},
    {"lefttoe_end", SEAT_ROLE_TOES_L},
    {"righttoe_end", SEAT_ROLE_TOES_R},
};

// Same spelling and order as the core's role names (src/body/roles.cpp);
// repeated here because apps link the public API only.
const char* const kRoleTexts[SEAT_ROLE_COUNT] = {
    "other",     "pelvis",     "spine_lower", "spine_middle", "spine_upper", "neck",
    "head",      "clavicle_l", "clavicle_r",  "upper_arm_l",  "upper_arm_r", "forearm_l",
    "forearm_r", "hand_l",     "hand_r",      "thigh_l",      "thigh_r",     "shin_l",
    "shin_r",    "foot_l",     "foot_r",      "toes_l",       "toes_r"};
static_assert(SEAT_ROLE_COUNT == 23, "a role was appended: name it in kRoleTexts");

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Glob match with '*' only; the patterns are short, so plain recursion is fine.
bool matches(const char* pattern, const char* text) {
  if (*pattern == '\0') return *text == '\0';
  if (*pattern == '*') {
    for (const char* t = text;; ++t) {
      if (matches(pattern + 1, t)) return true;
      if (*t == '\0') return false;
    }
  }
  return *pattern == *text && matches(pattern + 1, text + 1);
}

// Exporters put the rig's namespace before the bone ("mixamorig:Hips",
// "Character1:Hips"; Blender turns ':' into '_' for Mixamo rigs).
std::string bare_name(const std::string& joint_name) {
  std::string name = lower(joint_name);
  const size_t colon = name.rfind(':');
  if (colon != std::string::npos) name.erase(0, colon + 1);
  if (name.rfind("mixamorig", 0) == 0) {
    size_t i = std::strlen("mixamorig");
    while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i]))) ++i;
    if (i < name.size() && name[i] == '_') name.erase(0, i + 1);
  }
  return name;
}

template <size_t N>
int32_t lookup(const RoleRule (&rules)[N], const std::string& name) {
  for (const RoleRule& rule : rules) {
    if (matches(rule.pattern, name.c_str())) return rule.role;
  }
  return -1;
}

}  // namespace

const std::vector<std::string>& builtin_role_tables() {
  static const std::vector<std::string> kTables = {"cmu", "makehuman", "mixamo"};
  return kTables;
}

int32_t builtin_role(const std::string& table, const std::string& joint_name) {
  const std::string name = bare_name(joint_name);
  if (table == "cmu") return lookup(kCmuRules, name);
  if (table == "makehuman") return lookup(kMakeHumanRules, name);
  if (table == "mixamo") return lookup(kMixamoRules, name);
  if (table == "seat") return role_from_text(name);  // bones named by role, as seat writes them
  return -1;
}

int32_t role_from_text(const std::string& text) {
  for (int32_t role = 0; role < SEAT_ROLE_COUNT; ++role) {
    if (text == kRoleTexts[role]) return role;
  }
  return -1;
}

const char* role_text(int32_t role) {
  return role >= 0 && role < SEAT_ROLE_COUNT ? kRoleTexts[role] : nullptr;
}

}  // namespace seat_app
