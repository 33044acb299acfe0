#include "bvh.h"

#include "bounded_lines.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>
#include <system_error>

#include "angles.h"

namespace seat_app {
namespace {

// Deeper nesting than any real skeleton; stops a hostile file from exhausting
// the stack of the recursive parser.
constexpr int kMaxDepth = 256;

[[noreturn]] void fail(const std::string& file, size_t line, const std::string& what) {
  throw std::runtime_error(file + ":" + std::to_string(line) + ": " + what);
}

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

// ---- text ------------------------------------------------------------------

// A frame line holds a few numbers a channel; a clip of a few hundred
// joints and a million frames stays far inside these.
constexpr size_t kMaxBvhLineBytes = size_t{1} << 20;
constexpr size_t kMaxBvhBytes = size_t{1} << 30;

std::vector<std::string> read_lines(std::istream& in, const std::string& path) {
  BoundedLines reader(in, path, kMaxBvhLineBytes);
  std::vector<std::string> lines;
  std::string line;
  size_t bytes = 0;
  while (reader.next(line)) {
    bytes += line.size() + 1;
    if (bytes > kMaxBvhBytes) throw std::runtime_error(path + ": larger than 1 GiB");
    lines.push_back(line);
  }
  if (!lines.empty() && lines[0].rfind("\xEF\xBB\xBF", 0) == 0) lines[0].erase(0, 3);
  return lines;
}

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  return read_lines(in, path);
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }

// Whitespace-separated words; braces are words of their own even when glued
// to a name ("Hips{"), which some writers do.
std::vector<std::string> split_words(const std::string& line, bool braces) {
  std::vector<std::string> words;
  std::string word;
  auto flush = [&] {
    if (!word.empty()) words.push_back(word);
    word.clear();
  };
  for (char c : line) {
    if (is_space(c)) {
      flush();
    } else if (braces && (c == '{' || c == '}')) {
      flush();
      words.emplace_back(1, c);
    } else {
      word += c;
    }
  }
  flush();
  return words;
}

// A finite decimal number; locale-independent (from_chars), unlike strtod.
bool parse_double(const std::string& s, double& value) {
  const char* begin = s.data();
  const char* end = begin + s.size();
  if (begin != end && *begin == '+') ++begin;  // from_chars rejects a '+' sign
  const auto result = std::from_chars(begin, end, value);
  return result.ec == std::errc() && result.ptr == end && begin != end && std::isfinite(value);
}

// A non-negative decimal integer of at most `max`.
bool parse_count(const std::string& s, long max, long& value) {
  const char* begin = s.data();
  const char* end = begin + s.size();
  const auto result = std::from_chars(begin, end, value);
  return result.ec == std::errc() && result.ptr == end && value >= 0 && value <= max;
}

struct Token {
  std::string text;
  size_t line = 0;  // 1-based
};

// Token stream over the lines of the HIERARCHY part; remembers line numbers
// so every error can name its line, and knows where a line ends because the
// MOTION part is line-structured.
class Lexer {
 public:
  Lexer(std::string file, const std::vector<std::string>& lines)
      : file_(std::move(file)), lines_(lines) {}

  const std::string& file() const { return file_; }

  Token next(const std::string& expected) {
    if (!fill()) {
      fail(file_, std::max<size_t>(lines_.size(), 1),
           "unexpected end of file, expected " + expected);
    }
    return Token{words_[pos_++], line_};
  }

  // The next word of the current line, or nullptr at its end.
  const std::string* peek_on_line() const { return pos_ < words_.size() ? &words_[pos_] : nullptr; }

  size_t line() const { return line_; }

 private:
  bool fill() {
    while (pos_ == words_.size()) {
      if (next_line_ == lines_.size()) return false;
      words_ = split_words(lines_[next_line_++], true);
      pos_ = 0;
      line_ = next_line_;
    }
    return true;
  }

  std::string file_;
  const std::vector<std::string>& lines_;
  std::vector<std::string> words_;
  size_t pos_ = 0;
  size_t next_line_ = 0;  // 0-based index of the next line to split
  size_t line_ = 0;       // 1-based number of the line words_ came from
};

void expect(Lexer& lex, const std::string& word) {
  const Token t = lex.next(quoted(word));
  if (t.text != word) {
    fail(lex.file(), t.line, "expected " + quoted(word) + ", got " + quoted(t.text));
  }
}

double expect_number(Lexer& lex, const std::string& what) {
  const Token t = lex.next(what);
  double value = 0;
  if (!parse_double(t.text, value)) {
    fail(lex.file(), t.line, what + ": " + quoted(t.text) + " is not a finite number");
  }
  return value;
}

// ---- HIERARCHY ---------------------------------------------------------------

int channel_code(const std::string& name) {
  static const char* const kNames[] = {"xposition", "yposition", "zposition",
                                       "xrotation", "yrotation", "zrotation"};
  std::string low;
  for (char c : name) low += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (int code = 0; code < 6; ++code) {
    if (low == kNames[code]) return code;
  }
  return -1;
}

// Words that end a too-short CHANNELS list.
bool is_keyword(const std::string& word) {
  for (const char* k : {"JOINT", "End", "}", "{", "OFFSET", "CHANNELS", "ROOT", "MOTION"}) {
    if (word == k) return true;
  }
  return false;
}

Eigen::Vector3d read_offset(Lexer& lex) {
  expect(lex, "OFFSET");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = expect_number(lex, "OFFSET value");
  return v;
}

std::vector<int> read_channels(Lexer& lex) {
  expect(lex, "CHANNELS");
  const Token count = lex.next("channel count");
  long n = 0;
  if (!parse_count(count.text, 6, n)) {
    fail(lex.file(), count.line, "CHANNELS count " + quoted(count.text) + " is not 0..6");
  }
  std::vector<int> channels;
  for (long i = 0; i < n; ++i) {
    const Token t = lex.next("a channel name");
    const int code = channel_code(t.text);
    if (code < 0 && is_keyword(t.text)) {
      fail(lex.file(), t.line,
           "CHANNELS " + count.text + " but only " + std::to_string(i) + " channel names");
    }
    if (code < 0) {
      fail(lex.file(), t.line, quoted(t.text) + " is not a channel name (Xposition..Zrotation)");
    }
    for (int seen : channels) {
      if (seen == code) fail(lex.file(), t.line, "channel " + quoted(t.text) + " listed twice");
    }
    channels.push_back(code);
  }
  return channels;
}

// The rest of the keyword's line up to a '{': names may contain spaces.
std::string read_name(Lexer& lex, const Token& keyword) {
  std::string name;
  while (const std::string* word = lex.peek_on_line()) {
    if (*word == "{" || *word == "}") break;
    if (!name.empty()) name += ' ';
    name += lex.next("name").text;
  }
  if (name.empty()) fail(lex.file(), keyword.line, keyword.text + " needs a name");
  return name;
}

struct HierarchyParser {
  Lexer& lex;
  BvhClip& clip;
  std::map<std::string, size_t> name_lines;  // duplicate names make roles ambiguous

  void end_site(int joint, const Token& keyword) {
    expect(lex, "Site");
    BvhJoint& j = clip.joints[joint];
    if (j.end_site) fail(lex.file(), keyword.line, "a second End Site in " + quoted(j.name));
    expect(lex, "{");
    j.end_offset = read_offset(lex);
    expect(lex, "}");
    j.end_site = true;
  }

  // After "ROOT"/"JOINT": name { OFFSET CHANNELS (JOINT | End Site)* }
  void joint(int parent, const Token& keyword, int depth) {
    if (depth > kMaxDepth) fail(lex.file(), keyword.line, "joints nested too deeply");
    BvhJoint j;
    j.name = read_name(lex, keyword);
    j.parent = parent;
    const auto inserted = name_lines.emplace(j.name, keyword.line);
    if (!inserted.second) {
      fail(lex.file(), keyword.line,
           "duplicate joint name " + quoted(j.name) + " (first at line " +
               std::to_string(inserted.first->second) + ")");
    }
    expect(lex, "{");
    j.offset = read_offset(lex);
    j.channels = read_channels(lex);
    const int index = static_cast<int>(clip.joints.size());
    clip.joints.push_back(std::move(j));
    children(index, depth);
  }

  void children(int index, int depth) {
    for (;;) {
      const Token t = lex.next("JOINT, End Site or }");
      if (t.text == "}") return;
      if (t.text == "JOINT") {
        joint(index, t, depth + 1);
      } else if (t.text == "End") {
        end_site(index, t);
      } else if (channel_code(t.text) >= 0) {
        fail(lex.file(), t.line, "more channel names than the CHANNELS count");
      } else {
        fail(lex.file(), t.line, "expected JOINT, End Site or }, got " + quoted(t.text));
      }
    }
  }

  void roots() {
    expect(lex, "HIERARCHY");
    for (;;) {
      const Token t = lex.next("ROOT or MOTION");
      if (t.text == "MOTION") break;
      if (t.text != "ROOT") {
        fail(lex.file(), t.line, "expected ROOT or MOTION, got " + quoted(t.text));
      }
      joint(-1, t, 0);
    }
    if (clip.joints.empty()) fail(lex.file(), lex.line(), "MOTION before any ROOT");
  }
};

// ---- MOTION ------------------------------------------------------------------

// "Frames: N" (also "Frames:N").
int read_frame_count(Lexer& lex) {
  const Token t = lex.next("\"Frames:\"");
  std::string digits;
  if (t.text == "Frames:") {
    digits = lex.next("frame count").text;
  } else if (t.text.rfind("Frames:", 0) == 0) {
    digits = t.text.substr(7);
  } else {
    fail(lex.file(), t.line, "expected \"Frames:\", got " + quoted(t.text));
  }
  long n = 0;
  if (!parse_count(digits, INT_MAX, n)) {
    fail(lex.file(), lex.line(),
         "frame count " + quoted(digits) + " is not a non-negative integer");
  }
  return static_cast<int>(n);
}

// "Frame Time: t" (also "Frame Time:t"); must end its line, frames follow.
double read_frame_time(Lexer& lex) {
  expect(lex, "Frame");
  const Token t = lex.next("\"Time:\"");
  std::string text;
  if (t.text == "Time:") {
    text = lex.next("frame time").text;
  } else if (t.text.rfind("Time:", 0) == 0) {
    text = t.text.substr(5);
  } else {
    fail(lex.file(), t.line, "expected \"Frame Time:\", got " + quoted("Frame " + t.text));
  }
  double time = 0;
  if (!parse_double(text, time) || time < 0) {
    fail(lex.file(), lex.line(), "frame time " + quoted(text) + " is not a finite number >= 0");
  }
  if (const std::string* extra = lex.peek_on_line()) {
    fail(lex.file(), lex.line(), "unexpected " + quoted(*extra) + " after the frame time");
  }
  return time;
}

// One frame per line, exactly `channels` numbers each; blank lines skipped.
void read_frames(const std::string& file, const std::vector<std::string>& lines, size_t first_line,
                 int channels, BvhClip& clip) {
  clip.frames.reserve(std::min<size_t>(static_cast<size_t>(clip.frame_count), lines.size()));
  for (size_t i = first_line; i < lines.size(); ++i) {
    const std::vector<std::string> words = split_words(lines[i], false);
    if (words.empty()) continue;
    const size_t number = i + 1;
    const std::string frame = "frame " + std::to_string(clip.frames.size());
    if (clip.frames.size() == static_cast<size_t>(clip.frame_count)) {
      fail(file, number,
           "more frame lines than \"Frames: " + std::to_string(clip.frame_count) + "\"");
    }
    if (words.size() != static_cast<size_t>(channels)) {
      fail(file, number,
           frame + " has " + std::to_string(words.size()) + " values, the hierarchy has " +
               std::to_string(channels) + " channels");
    }
    std::vector<double> values(words.size());
    for (size_t k = 0; k < words.size(); ++k) {
      if (!parse_double(words[k], values[k])) {
        fail(file, number,
             frame + " value " + std::to_string(k + 1) + ": " + quoted(words[k]) +
                 " is not a finite number");
      }
    }
    clip.frames.push_back(std::move(values));
  }
  if (clip.frames.size() != static_cast<size_t>(clip.frame_count)) {
    fail(file, lines.size(),
         "\"Frames: " + std::to_string(clip.frame_count) + "\" but " +
             std::to_string(clip.frames.size()) + " frame lines");
  }
}

// ---- roles -------------------------------------------------------------------

// The built-in table that knows the most joint names; ties are refused
// because cmu and mixamo give the same names (Spine, Spine1) different roles.
std::string detect_table(const BvhClip& clip, bool have_user_map) {
  std::string best;
  int best_count = 0;
  bool tie = false;
  for (const std::string& table : builtin_role_tables()) {
    int count = 0;
    for (const BvhJoint& j : clip.joints) count += builtin_role(table, j.name) >= 0 ? 1 : 0;
    if (count > best_count) {
      best = table;
      best_count = count;
      tie = false;
    } else if (count == best_count && count > 0) {
      tie = true;
      best += " and " + table;
    }
  }
  if (tie) {
    throw std::runtime_error("role table auto: the joint names fit " + best +
                             " equally well; choose the table");
  }
  if (best_count == 0 && !have_user_map) {
    throw std::runtime_error(
        "role table auto: no built-in table (cmu, makehuman, mixamo) knows these joint "
        "names; give a role map file");
  }
  return best;  // empty: only the user map assigns roles
}

std::string role_list() {
  std::string list;
  for (int32_t r = 0; role_text(r) != nullptr; ++r) {
    list += (r ? ", " : "") + std::string(role_text(r));
  }
  return list;
}

// "JointName role_name" per line; the joint name may contain spaces (the role
// is the last word), '#' starts a comment.
void apply_user_map(BvhClip& clip, const std::string& path) {
  std::map<std::string, int> index;
  for (size_t j = 0; j < clip.joints.size(); ++j) index[clip.joints[j].name] = static_cast<int>(j);
  std::map<std::string, size_t> seen;
  const std::vector<std::string> lines = read_lines(path);
  for (size_t i = 0; i < lines.size(); ++i) {
    const size_t number = i + 1;
    std::vector<std::string> words = split_words(lines[i].substr(0, lines[i].find('#')), false);
    if (words.empty()) continue;
    if (words.size() < 2) fail(path, number, "expected \"JointName role_name\"");
    const int32_t role = role_from_text(words.back());
    if (role < 0) {
      fail(path, number, "unknown role " + quoted(words.back()) + " (" + role_list() + ")");
    }
    words.pop_back();
    std::string name = words[0];
    for (size_t k = 1; k < words.size(); ++k) name += " " + words[k];
    const auto joint = index.find(name);
    if (joint == index.end()) fail(path, number, "the clip has no joint " + quoted(name));
    const auto first = seen.emplace(name, number);
    if (!first.second) {
      fail(path, number,
           "joint " + quoted(name) + " already mapped at line " +
               std::to_string(first.first->second));
    }
    clip.joints[joint->second].role = role;
  }
}

// ---- forward kinematics --------------------------------------------------------

Eigen::Vector3d axis_of(int channel) { return Eigen::Vector3d::Unit(channel - kBvhXrotation); }

struct WorldPose {
  std::vector<Eigen::Isometry3d> world;      // joint frame -> BVH world
  std::vector<Eigen::Vector3d> translation;  // OFFSET + position channels
};

// BVH semantics: local = T(OFFSET + position channels) * R1 * R2 * R3 in
// channel order (intrinsic rotations about the already-rotated axes).
WorldPose world_pose(const BvhClip& clip, const std::vector<double>& values) {
  WorldPose pose;
  pose.world.resize(clip.joints.size());
  pose.translation.resize(clip.joints.size());
  size_t k = 0;
  for (size_t j = 0; j < clip.joints.size(); ++j) {
    const BvhJoint& joint = clip.joints[j];
    Eigen::Vector3d t = joint.offset;
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    for (int channel : joint.channels) {
      const double v = values[k++];
      if (channel <= kBvhZposition) {
        t[channel] += v;
      } else {
        r = r * Eigen::AngleAxisd(to_radians(v), axis_of(channel)).toRotationMatrix();
      }
    }
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    local.linear() = r;
    local.translation() = t;
    pose.world[j] = joint.parent < 0 ? local : pose.world[joint.parent] * local;
    pose.translation[j] = t;
  }
  return pose;
}

bool is_trunk(int32_t role) {
  return role == SEAT_ROLE_PELVIS || role == SEAT_ROLE_SPINE_LOWER ||
         role == SEAT_ROLE_SPINE_MIDDLE || role == SEAT_ROLE_SPINE_UPPER || role == SEAT_ROLE_NECK;
}

struct Tree {
  std::vector<std::vector<int>> children;
  std::vector<bool> leads_to_head;  // the joint or a descendant has role head
};

Tree make_tree(const BvhClip& clip) {
  Tree tree;
  const size_t n = clip.joints.size();
  tree.children.resize(n);
  tree.leads_to_head.assign(n, false);
  for (size_t j = 0; j < n; ++j) {
    if (clip.joints[j].parent >= 0) {
      tree.children[clip.joints[j].parent].push_back(static_cast<int>(j));
    }
  }
  for (size_t j = n; j-- > 0;) {  // children come after parents
    if (clip.joints[j].role == SEAT_ROLE_HEAD) tree.leads_to_head[j] = true;
    const int parent = clip.joints[j].parent;
    if (parent >= 0 && tree.leads_to_head[j]) tree.leads_to_head[parent] = true;
  }
  return tree;
}

// The child a joint's bone points to: the first one, except that a trunk
// joint points up the trunk rather than into a hip or shoulder connector.
int tail_child(const BvhClip& clip, const Tree& tree, int j) {
  const std::vector<int>& kids = tree.children[j];
  if (kids.empty()) return -1;
  if (is_trunk(clip.joints[j].role)) {
    for (int c : kids) {
      if (tree.leads_to_head[c]) return c;
    }
  }
  return kids.front();
}

// Children at zero offset (cgspeed's Neck under Spine1, FingerBase under
// Hand) sit on the joint and would give a zero-length bone; follow them on.
Eigen::Vector3d tail_point(const BvhClip& clip, const Tree& tree, const WorldPose& pose, int j) {
  for (;;) {
    const int c = tail_child(clip, tree, j);
    if (c < 0) {
      const BvhJoint& joint = clip.joints[j];
      return joint.end_site ? Eigen::Vector3d(pose.world[j] * joint.end_offset)
                            : Eigen::Vector3d(pose.world[j].translation());
    }
    if (pose.translation[c].norm() > 0) return pose.world[c].translation();
    j = c;
  }
}

int first_with_role(const BvhClip& clip, int32_t role) {
  for (size_t j = 0; j < clip.joints.size(); ++j) {
    if (clip.joints[j].role == role) return static_cast<int>(j);
  }
  throw std::runtime_error(std::string("pose_frame: no joint has role ") + role_text(role) +
                           " (call assign_roles, or map one)");
}

void check_clip(const BvhClip& clip, int frame, double metres_per_unit) {
  if (!(metres_per_unit > 0) || !std::isfinite(metres_per_unit)) {
    throw std::runtime_error("pose_frame: metres_per_unit must be finite and positive");
  }
  if (frame < 0 || static_cast<size_t>(frame) >= clip.frames.size()) {
    throw std::runtime_error("pose_frame: frame " + std::to_string(frame) +
                             " out of range (the clip has " + std::to_string(clip.frames.size()) +
                             " frames)");
  }
  if (clip.frames[frame].size() != static_cast<size_t>(clip.channel_count())) {
    throw std::runtime_error("pose_frame: frame " + std::to_string(frame) + " has " +
                             std::to_string(clip.frames[frame].size()) +
                             " values, the joints have " + std::to_string(clip.channel_count()) +
                             " channels");
  }
}

// BVH (Y up, facing +Z, left +X) -> seat (Z up, facing -X, left -Y):
// (x, y, z) = (-z, -x, y), a proper rotation (det +1), so nothing is mirrored.
Eigen::Matrix3d bvh_to_seat() {
  Eigen::Matrix3d m;
  m << 0, 0, -1,  //
      -1, 0, 0,   //
      0, 1, 0;
  return m;
}

// Turns about Z so the horizontal right->left hip axis points to -Y and moves
// the hip-joint centre to x = y = 0. Returns the angle turned (radians).
double level_heading(std::vector<PosedJoint>& joints, int left, int right) {
  const Eigen::Vector3d axis = joints[left].head - joints[right].head;
  if (std::hypot(axis.x(), axis.y()) < 1e-9) {
    throw std::runtime_error("pose_frame: the hip joints are vertically aligned; no heading");
  }
  const double turn = -kPi / 2 - std::atan2(axis.y(), axis.x());
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Vector3d centre = rz * (joints[left].head + joints[right].head) / 2;
  centre.z() = 0;  // heights stay above the capture floor
  for (PosedJoint& p : joints) {
    p.head = rz * p.head - centre;
    p.tail = rz * p.tail - centre;
  }
  return turn;
}

double wrap_degrees(double deg) {
  deg = std::fmod(deg, 360.0);
  if (deg > 180) deg -= 360;
  if (deg <= -180) deg += 360;
  return deg;
}

// ---- units ---------------------------------------------------------------------

// Largest extent of the rest skeleton (all channels zero), end sites included.
double rest_extent(const BvhClip& clip) {
  std::vector<Eigen::Vector3d> at(clip.joints.size());
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY);
  Eigen::Vector3d hi = -lo;
  for (size_t j = 0; j < clip.joints.size(); ++j) {
    const BvhJoint& joint = clip.joints[j];
    at[j] = joint.offset + (joint.parent >= 0 ? at[joint.parent] : Eigen::Vector3d::Zero());
    lo = lo.cwiseMin(at[j]);
    hi = hi.cwiseMax(at[j]);
    if (joint.end_site) {
      lo = lo.cwiseMin(at[j] + joint.end_offset);
      hi = hi.cwiseMax(at[j] + joint.end_offset);
    }
  }
  return clip.joints.empty() ? 0.0 : (hi - lo).maxCoeff();
}

bool has_joint(const BvhClip& clip, const std::string& name) {
  for (const BvhJoint& j : clip.joints) {
    if (j.name == name) return true;
  }
  return false;
}

}  // namespace

int BvhClip::channel_count() const {
  int n = 0;
  for (const BvhJoint& j : joints) n += static_cast<int>(j.channels.size());
  return n;
}

BvhClip read_bvh(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  return read_bvh(in, path);
}

BvhClip read_bvh(std::istream& in, const std::string& path) {
  const std::vector<std::string> lines = read_lines(in, path);
  Lexer lex(path, lines);
  BvhClip clip;
  HierarchyParser{lex, clip, {}}.roots();
  clip.frame_count = read_frame_count(lex);
  clip.frame_time = read_frame_time(lex);
  read_frames(path, lines, lex.line(), clip.channel_count(), clip);
  return clip;
}

void assign_roles(BvhClip& clip, const std::string& table, const std::string& user_map_path) {
  std::string chosen = table;
  if (table == "auto") {
    chosen = detect_table(clip, !user_map_path.empty());
  } else if (table == "none") {
    chosen.clear();
  } else {
    const std::vector<std::string>& known = builtin_role_tables();
    if (std::find(known.begin(), known.end(), table) == known.end()) {
      throw std::runtime_error("unknown role table " + quoted(table) +
                               " (auto, cmu, makehuman, mixamo, none)");
    }
  }
  for (BvhJoint& j : clip.joints) {
    const int32_t role = chosen.empty() ? -1 : builtin_role(chosen, j.name);
    j.role = role >= 0 ? role : SEAT_ROLE_OTHER;
  }
  if (!user_map_path.empty()) apply_user_map(clip, user_map_path);
}

std::vector<PosedJoint> pose_frame(const BvhClip& clip, int frame, double metres_per_unit,
                                   double* yaw_removed_deg) {
  check_clip(clip, frame, metres_per_unit);
  const int left = first_with_role(clip, SEAT_ROLE_THIGH_L);
  const int right = first_with_role(clip, SEAT_ROLE_THIGH_R);
  const WorldPose pose = world_pose(clip, clip.frames[frame]);
  const Tree tree = make_tree(clip);
  const Eigen::Matrix3d to_seat = metres_per_unit * bvh_to_seat();
  std::vector<PosedJoint> out;
  out.reserve(clip.joints.size());
  for (size_t j = 0; j < clip.joints.size(); ++j) {
    const BvhJoint& joint = clip.joints[j];
    const Eigen::Vector3d head = pose.world[j].translation();
    const Eigen::Vector3d tail = tail_point(clip, tree, pose, static_cast<int>(j));
    out.push_back(PosedJoint{joint.name, joint.parent, joint.role, to_seat * head, to_seat * tail});
  }
  const double turn = level_heading(out, left, right);
  if (yaw_removed_deg) *yaw_removed_deg = wrap_degrees(to_degrees(-turn));
  return out;
}

double guess_metres_per_unit(const BvhClip& clip) {
  const double extent = rest_extent(clip);
  if (!(extent > 0) || !std::isfinite(extent)) {
    throw std::runtime_error("cannot guess the unit of a skeleton without extent");
  }
  // A person's rest skeleton (joints and end sites, T- or A-pose) spans about
  // 1.4-1.8 m: the cgspeed subjects span 1.4-1.6 m, MakeHuman's 1.6-1.7 m.
  constexpr double kHumanExtent = 1.6;
  const bool cgspeed =
      has_joint(clip, "LHipJoint") && has_joint(clip, "RHipJoint") && has_joint(clip, "LowerBack");
  const double cgspeed_extent = extent * kCgspeedMetresPerUnit;
  if (cgspeed && cgspeed_extent > 0.8 && cgspeed_extent < 2.5) return kCgspeedMetresPerUnit;
  // Otherwise the common unit closest to a human size (m, dm, cm, mm, inch).
  double best = 1.0;
  for (double unit : {1.0, 0.1, 0.01, 0.001, 0.0254}) {
    if (std::abs(std::log(extent * unit / kHumanExtent)) <
        std::abs(std::log(extent * best / kHumanExtent))) {
      best = unit;
    }
  }
  return best;
}

}  // namespace seat_app
