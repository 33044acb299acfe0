#include "body_set.h"
#include "option_checks.h"

#include <algorithm>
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
