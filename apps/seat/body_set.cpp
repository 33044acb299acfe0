#include "body_set.h"
#include "option_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>

#include "body_source.h"
#include "bvh.h"

namespace seat_app {
namespace {

std::string in_data(const BodySetOptions& o, const std::string& dir, const char* sub) {
  if (!dir.empty() || o.data_dir.empty()) return dir;
  return (std::filesystem::path(o.data_dir) / sub).string();
}

BodySpec manikin_spec(const BodySetOptions& o, const ManikinShape& shape) {
  BodySpec spec;
  spec.shape = shape.label;
  spec.source.sex = shape.sex;
  spec.source.stature = shape.stature_m;
  spec.source.mass_kg = shape.mass_kg;
  spec.source.vertices = o.vertices;
  return spec;
}

void add_poses(const BodySetOptions& o, const ManikinShape& shape, std::vector<BodySpec>& out) {
  for (int32_t pose = 0; pose < SEAT_POSE_COUNT; ++pose) {
    BodySpec spec = manikin_spec(o, shape);
    spec.source.pose = seat_pose_name(pose);
    spec.name = spec.source.pose;
    out.push_back(std::move(spec));
  }
}

void add_fixtures(const std::string& dir, std::vector<BodySpec>& out) {
  for (const std::string& path : fixtures_in(dir, true)) {
    BodySpec spec;
    spec.kind = BodySpec::Kind::kFixture;
    spec.name = std::filesystem::path(path).stem().string();
    spec.path = path;
    out.push_back(std::move(spec));
  }
}

struct Clip {
  std::string path;
  int frames = -1;  // -1: unreadable (the problem printed)
};

std::vector<Clip> clips_in(const std::string& dir) {
  std::vector<Clip> out;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error))
    if (entry.path().extension() == ".bvh") out.push_back({entry.path().string()});
  if (error)
    std::fprintf(stderr, "seat: cannot list %s: %s\n", dir.c_str(), error.message().c_str());
  std::sort(out.begin(), out.end(), [](const Clip& a, const Clip& b) { return a.path < b.path; });
  for (Clip& clip : out) {
    try {
      clip.frames = read_bvh(clip.path).frame_count;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "seat: %s\n", e.what());
    }
  }
  return out;
}

// Every frame, the calibration T-poses included: they show how a standing
// body is turned away.
void add_clip(const BodySetOptions& o, const ManikinShape& shape, const Clip& clip,
              std::vector<BodySpec>& out) {
  if (clip.frames < 0) {
    BodySpec spec = manikin_spec(o, shape);
    spec.kind = BodySpec::Kind::kUnreadable;
    spec.name = clip.path;
    out.push_back(std::move(spec));
    return;
  }
  const std::string file = std::filesystem::path(clip.path).filename().string();
  for (int frame = 0; frame < clip.frames; ++frame) {
    BodySpec spec = manikin_spec(o, shape);
    spec.source.bvh = clip.path;
    spec.source.frame = frame;
    spec.name = file + ":" + std::to_string(frame);
    out.push_back(std::move(spec));
  }
}

}  // namespace

void add_body_set_options(CLI::App* c, BodySetOptions& o) {
  CLI::Option* fixtures =
      c->add_option("--fixtures", o.fixtures_dir, "every fixture (NAME.obj) of this folder");
  CLI::Option* clips =
      c->add_option("--bvh-dir", o.bvh_dir, "every frame of every BVH clip of this folder");
  c->add_option("--data", o.data_dir,
                "both of a folder laid out as the development data: DIR/fixtures and DIR/cmu_bvh")
      ->excludes(fixtures)
      ->excludes(clips);
  c->add_flag("--no-poses", o.no_poses, "leave out the pose library");
  c->add_option("--vertices", o.vertices, manikin_vertices_help())
      ->check(whole_number(1, INT32_MAX));
}

ManikinShape default_shape() { return ManikinShape{}; }

std::vector<ManikinShape> test_shapes() {
  return {{"m1.75/75", "male", 1.75, 75},
          {"f1.62/62", "female", 1.62, 62},
          {"m1.95/100", "male", 1.95, 100},
          {"f1.50/48", "female", 1.50, 48},
          {"m1.70/110", "male", 1.70, 110}};
}

std::vector<BodySpec> list_bodies(const BodySetOptions& o,
                                  const std::vector<ManikinShape>& shapes) {
  std::vector<BodySpec> out;
  if (!o.no_poses)
    for (const ManikinShape& shape : shapes) add_poses(o, shape, out);
  const std::string fixtures = in_data(o, o.fixtures_dir, "fixtures");
  if (!fixtures.empty()) add_fixtures(fixtures, out);
  const std::string clip_dir = in_data(o, o.bvh_dir, "cmu_bvh");
  if (clip_dir.empty()) return out;
  const std::vector<Clip> clips = clips_in(clip_dir);
  for (const ManikinShape& shape : shapes)
    for (const Clip& clip : clips) add_clip(o, shape, clip, out);
  return out;
}

std::vector<BodySpec> list_sitting_set(const std::string& data_dir, int vertices) {
  BodySetOptions o;
  o.vertices = vertices;
  std::vector<BodySpec> out;
  for (const ManikinShape& shape : test_shapes()) {
    std::vector<BodySpec> poses;
    add_poses(o, shape, poses);
    for (BodySpec& spec : poses) {
      if (spec.name == "standing" || spec.name == "half_standing_wall") continue;
      spec.name += " " + shape.label;
      out.push_back(std::move(spec));
    }
  }
  const std::filesystem::path dir(data_dir);
  for (const std::string& path : fixtures_in((dir / "fixtures").string(), false)) {
    BodySpec spec;
    spec.kind = BodySpec::Kind::kFixture;
    spec.name = std::filesystem::path(path).stem().string();
    spec.path = path;
    out.push_back(std::move(spec));
  }
  const std::vector<Clip> clips = clips_in((dir / "cmu_bvh").string());
  for (const ManikinShape& shape : test_shapes()) {
    for (const Clip& clip : clips) {
      std::vector<BodySpec> frames;
      add_clip(o, shape, clip, frames);
      for (BodySpec& spec : frames) {
        spec.name += " " + shape.label;
        out.push_back(std::move(spec));
      }
    }
  }
  return out;
}

bool standing_frame(const seat_body_t* body) {
  uint64_t count = 0;
  if (seat_body_copy_joints(body, nullptr, 0, &count) != SEAT_OK) return false;
  std::vector<seat_joint_t> joints(count);
  if (seat_body_copy_joints(body, joints.data(), count, &count) != SEAT_OK) return false;
  double down[3] = {0, 0, 0};
  for (const seat_joint_t& j : joints) {
    if (j.role != SEAT_ROLE_THIGH_L && j.role != SEAT_ROLE_THIGH_R) continue;
    const double d[3] = {j.tail[0] - j.head[0], j.tail[1] - j.head[1], j.tail[2] - j.head[2]};
    const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (n > 0)
      for (int k = 0; k < 3; ++k) down[k] += d[k] / n;
  }
  const double n = std::sqrt(down[0] * down[0] + down[1] * down[1] + down[2] * down[2]);
  constexpr double kStandingCos = 0.819;  // cos 35 degrees
  return n > 0 && -down[2] / n > kStandingCos;
}

bool make_listed_body(seat_context_t* ctx, const BodySpec& spec, MadeBody* out) {
  switch (spec.kind) {
    case BodySpec::Kind::kManikin:
      return make_manikin_body(ctx, spec.source, out) == 0;
    case BodySpec::Kind::kFixture:
      return make_fixture_body(ctx, BodySourceOptions{}, spec.path, 1, out);
    default:
      return false;
  }
}

}  // namespace seat_app
