#include "body_io.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "angles.h"
#include "render_png.h"

namespace seat_app {

BodyArrays read_body(const seat_body_t* body) {
  BodyArrays b;
  b.stats.struct_size = sizeof b.stats;
  seat_body_stats(body, &b.stats);
  uint64_t n = 0;
  seat_body_copy_positions(body, nullptr, 0, &n);
  b.positions.resize(n);
  b.normals.resize(n);
  seat_body_copy_positions(body, b.positions.data(), n, &n);
  seat_body_copy_normals(body, b.normals.data(), n, &n);
  seat_body_copy_triangles(body, nullptr, 0, &n);
  b.triangles.resize(n);
  seat_body_copy_triangles(body, b.triangles.data(), n, &n);
  seat_body_copy_joints(body, nullptr, 0, &n);
  b.joints.resize(n);
  seat_body_copy_joints(body, b.joints.data(), n, &n);
  b.influences = b.stats.max_influences;
  const uint64_t vertices = b.stats.vertex_count;
  b.influence_joints.resize(vertices * b.influences);
  b.influence_weights.resize(vertices * b.influences);
  seat_body_copy_influences(body, b.influences, b.influence_joints.data(),
                            b.influence_weights.data(), vertices, &n);
  return b;
}

namespace {

using Vec3 = std::array<double, 3>;

Vec3 axis_vector(int32_t axis, const Vec3& fallback) {
  switch (axis) {
    case SEAT_AXIS_POS_X:
      return {1, 0, 0};
    case SEAT_AXIS_NEG_X:
      return {-1, 0, 0};
    case SEAT_AXIS_POS_Y:
      return {0, 1, 0};
    case SEAT_AXIS_NEG_Y:
      return {0, -1, 0};
    case SEAT_AXIS_POS_Z:
      return {0, 0, 1};
    case SEAT_AXIS_NEG_Z:
      return {0, 0, -1};
    default:
      return fallback;
  }
}

double dot(const Vec3& a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Seat's axes (x towards the back, y towards the right, z up) in the frame's axes.
struct SeatAxes {
  Vec3 x, y, z;
  double metres_per_unit;
};

SeatAxes seat_axes(const BodyFrame& f) {
  const Vec3 up = axis_vector(f.up_axis, {0, 0, 1});
  const Vec3 forward = axis_vector(f.forward_axis, {-1, 0, 0});
  const Vec3 left = {up[1] * forward[2] - up[2] * forward[1],
                     up[2] * forward[0] - up[0] * forward[2],
                     up[0] * forward[1] - up[1] * forward[0]};
  return {{-forward[0], -forward[1], -forward[2]},
          {-left[0], -left[1], -left[2]},
          up,
          f.units_per_metre > 0 ? 1.0 / f.units_per_metre : 1.0};
}

void turn_in_place(const SeatAxes& axes, double scale, double* p) {
  const Vec3 q = {scale * dot(axes.x, p), scale * dot(axes.y, p), scale * dot(axes.z, p)};
  std::copy(q.begin(), q.end(), p);
}

}  // namespace

void points_to_seat_frame(const BodyFrame& frame, std::vector<double>& xyz) {
  const SeatAxes axes = seat_axes(frame);
  for (size_t i = 0; i + 2 < xyz.size(); i += 3) turn_in_place(axes, axes.metres_per_unit, &xyz[i]);
}

void body_to_seat_frame(const BodyFrame& frame, BodyArrays& b) {
  const SeatAxes axes = seat_axes(frame);
  points_to_seat_frame(frame, b.positions);
  for (size_t i = 0; i + 2 < b.normals.size(); i += 3) turn_in_place(axes, 1.0, &b.normals[i]);
  for (seat_joint_t& j : b.joints) {
    turn_in_place(axes, axes.metres_per_unit, j.head);
    turn_in_place(axes, axes.metres_per_unit, j.tail);
  }
  b.stats.volume *= std::pow(axes.metres_per_unit, 3);
}

namespace {

constexpr const char* kSeatFrame = "right-handed, Z up, facing -X, left -Y";

bool write_obj(const std::string& path, const std::string& name, const FixtureSource& source,
               const BodyArrays& b) {
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  std::fprintf(f, "# %s, written by seat %s\n# frame: metres, %s\n", name.c_str(),
               seat_version_string(), kSeatFrame);
  if (!source.description.empty()) std::fprintf(f, "# source: %s\n", source.description.c_str());
  std::fprintf(f, "o %s\ng body\n", name.c_str());
  for (size_t i = 0; i + 2 < b.positions.size(); i += 3) {
    std::fprintf(f, "v %.6f %.6f %.6f\n", b.positions[i], b.positions[i + 1], b.positions[i + 2]);
  }
  for (size_t i = 0; i + 2 < b.normals.size(); i += 3) {
    std::fprintf(f, "vn %.6f %.6f %.6f\n", b.normals[i], b.normals[i + 1], b.normals[i + 2]);
  }
  for (size_t i = 0; i + 2 < b.triangles.size(); i += 3) {
    const unsigned a = b.triangles[i] + 1, c = b.triangles[i + 1] + 1, d = b.triangles[i + 2] + 1;
    std::fprintf(f, "f %u//%u %u//%u %u//%u\n", a, a, c, c, d, d);
  }
  return std::fclose(f) == 0;
}

nlohmann::json vec3(const double* v) { return {v[0], v[1], v[2]}; }

nlohmann::json known(double v) { return v > 0 ? nlohmann::json(v) : nlohmann::json(nullptr); }

constexpr int kFixtureInfluences = 4;
constexpr long kMicro = 1000000;

// One weights row of the format: the 4 largest influences renormalised, in
// millionths, the largest absorbing the rounding so the row sums to 1.
std::vector<std::pair<int32_t, long>> fixture_weight_row(const BodyArrays& b, size_t v) {
  std::vector<std::pair<int32_t, double>> row;
  for (uint32_t k = 0; k < b.influences; ++k) {
    const int32_t joint = b.influence_joints[v * b.influences + k];
    const double w = b.influence_weights[v * b.influences + k];
    if (joint >= 0 && w > 0) row.push_back({joint, w});
  }
  std::stable_sort(row.begin(), row.end(),
                   [](const auto& x, const auto& y) { return x.second > y.second; });
  if (row.size() > kFixtureInfluences) row.resize(kFixtureInfluences);
  double sum = 0;
  for (const auto& r : row) sum += r.second;
  std::vector<std::pair<int32_t, long>> out;
  long rest = kMicro;
  for (size_t k = 1; k < row.size(); ++k) {
    const long micro = std::lround(row[k].second / sum * kMicro);
    if (micro <= 0) continue;
    out.push_back({row[k].first, micro});
    rest -= micro;
  }
  if (!row.empty()) out.insert(out.begin(), {row[0].first, rest});
  return out;
}

nlohmann::json weights_json(const BodyArrays& b) {
  nlohmann::json indices = nlohmann::json::array(), weights = nlohmann::json::array();
  for (size_t v = 0; v < b.stats.vertex_count; ++v) {
    nlohmann::json ji = nlohmann::json::array(), jw = nlohmann::json::array();
    for (const auto& [joint, micro] : fixture_weight_row(b, v)) {
      ji.push_back(joint);
      jw.push_back(static_cast<double>(micro) / kMicro);
    }
    indices.push_back(ji);
    weights.push_back(jw);
  }
  return {{"joint_indices", indices}, {"joint_weights", weights}};
}

const seat_joint_t* first_of_role(const BodyArrays& b, int32_t role) {
  for (const seat_joint_t& j : b.joints)
    if (j.role == role) return &j;
  return nullptr;
}

double degrees(double radians) { return to_degrees(radians); }

// Degrees below horizontal of a -> b (negative: b higher).
double below_horizontal(const double* a, const double* b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1], dz = b[2] - a[2];
  return degrees(std::atan2(-dz, std::hypot(dx, dy)));
}

// The angle between a -> b and b -> c: 0 for a straight limb.
double flexion(const double* a, const double* b, const double* c) {
  const Vec3 u = {b[0] - a[0], b[1] - a[1], b[2] - a[2]},
             w = {c[0] - b[0], c[1] - b[1], c[2] - b[2]};
  const double nu = std::sqrt(dot(u, u.data())), nw = std::sqrt(dot(w, w.data()));
  if (!(nu > 0 && nw > 0)) return 0;
  return degrees(std::acos(std::clamp(dot(u, w.data()) / (nu * nw), -1.0, 1.0)));
}

// Section 7.4's fixture_metrics, measured on the joints (null without legs or neck).
nlohmann::json fixture_metrics(const BodyArrays& b) {
  const seat_joint_t* thigh_l = first_of_role(b, SEAT_ROLE_THIGH_L);
  const seat_joint_t* thigh_r = first_of_role(b, SEAT_ROLE_THIGH_R);
  const seat_joint_t* shin_l = first_of_role(b, SEAT_ROLE_SHIN_L);
  const seat_joint_t* shin_r = first_of_role(b, SEAT_ROLE_SHIN_R);
  const seat_joint_t* foot_l = first_of_role(b, SEAT_ROLE_FOOT_L);
  const seat_joint_t* foot_r = first_of_role(b, SEAT_ROLE_FOOT_R);
  const seat_joint_t* neck = first_of_role(b, SEAT_ROLE_NECK);
  if (!thigh_l || !thigh_r || !shin_l || !shin_r || !foot_l || !foot_r) return nullptr;
  double hipc[3];
  for (int i = 0; i < 3; ++i) hipc[i] = 0.5 * (thigh_l->head[i] + thigh_r->head[i]);
  nlohmann::json m = {{"hipc_z", hipc[2]},
                      {"knee_z", 0.5 * (shin_l->head[2] + shin_r->head[2])},
                      {"ankle_z", 0.5 * (foot_l->head[2] + foot_r->head[2])},
                      {"thighL", below_horizontal(thigh_l->head, shin_l->head)},
                      {"thighR", below_horizontal(thigh_r->head, shin_r->head)},
                      {"kneeL", flexion(thigh_l->head, shin_l->head, foot_l->head)},
                      {"kneeR", flexion(thigh_r->head, shin_r->head, foot_r->head)},
                      {"trunk", nullptr}};
  if (neck) {
    // + = towards the knees, which lie at -X
    m["trunk"] =
        degrees(std::atan2(-(neck->head[0] - hipc[0]), neck->head[2] - hipc[2])) + 0.0;  // no -0
  }
  return m;
}

double lowest_z(const BodyArrays& b) {
  double z = INFINITY;
  for (size_t i = 2; i < b.positions.size(); i += 3) z = std::min(z, b.positions[i]);
  return std::isfinite(z) ? z : 0.0;
}

nlohmann::json joints_json(const BodyArrays& b, const FixtureSource& source) {
  const bool named = source.joint_names.size() == b.joints.size();
  nlohmann::json joints = nlohmann::json::array();
  for (size_t i = 0; i < b.joints.size(); ++i) {
    const seat_joint_t& jt = b.joints[i];
    const char* role = seat_role_name(jt.role);
    joints.push_back({{"name", named ? source.joint_names[i] : std::string(role)},
                      {"role", role},
                      {"parent", jt.parent},
                      {"head", vec3(jt.head)},
                      {"tail", vec3(jt.tail)}});
  }
  return joints;
}

// The elements of an array, one a line (the format's greppable layout).
void write_rows(std::ostream& out, const nlohmann::json& rows) {
  out << "[\n";
  for (size_t i = 0; i < rows.size(); ++i)
    out << rows[i].dump() << (i + 1 < rows.size() ? ",\n" : "\n");
  out << "]";
}

bool write_skeleton(const std::string& path, const std::string& name, const FixtureSource& source,
                    const BodyArrays& b) {
  const nlohmann::json body =
      source.description.empty() ? nlohmann::json(nullptr) : nlohmann::json(source.description);
  const std::vector<std::pair<const char*, nlohmann::json>> fields = {
      {"units", "m"},
      {"frame", kSeatFrame},
      {"name", name},
      {"obj", name + ".obj"},
      {"vertex_count", b.stats.vertex_count},
      {"triangle_count", b.stats.triangle_count},
      {"source", {{"tool", std::string("seat ") + seat_version_string()}, {"body", body}}},
      {"mass_kg_estimate", b.stats.mass_kg},
      {"stature_m", known(source.stature_m)},
      {"volume_m3", b.stats.volume},
      {"rest_volume_m3", known(source.rest_volume_m3)},
      {"min_z_m", lowest_z(b)},
      {"fixture_metrics", fixture_metrics(b)}};
  const nlohmann::json weights = weights_json(b);
  std::ofstream out(path);
  out << "{\n";
  for (const auto& [key, value] : fields)
    out << nlohmann::json(key).dump() << ": " << value.dump() << ",\n";
  out << "\"joints\": ";
  write_rows(out, joints_json(b, source));
  out << ",\n\"weights\": {\n\"joint_indices\": ";
  write_rows(out, weights["joint_indices"]);
  out << ",\n\"joint_weights\": ";
  write_rows(out, weights["joint_weights"]);
  out << "\n}\n}\n";
  return static_cast<bool>(out);
}

}  // namespace

bool write_fixture(const std::string& stem, const std::string& name, const BodyArrays& b,
                   std::string* error, const FixtureSource& source) {
  if (!write_obj(stem + ".obj", name, source, b)) {
    *error = "cannot write " + stem + ".obj";
    return false;
  }
  if (!write_skeleton(stem + ".skel.json", name, source, b)) {
    *error = "cannot write " + stem + ".skel.json";
    return false;
  }
  return true;
}

namespace {

// A colour per role, distinct for left and right: legs warm, arms cool,
// trunk green-grey, head pale.
const uint8_t kRoleColours[SEAT_ROLE_COUNT][3] = {
    {128, 128, 128}, {70, 140, 90},   {90, 160, 100}, {110, 175, 110}, {130, 190, 120},
    {200, 200, 150}, {235, 225, 200}, {60, 90, 170},  {90, 60, 170},   {70, 120, 210},
    {120, 70, 210},  {80, 160, 230},  {160, 80, 230}, {100, 200, 240}, {200, 100, 240},
    {200, 80, 60},   {220, 120, 40},  {220, 110, 90}, {240, 160, 60},  {230, 150, 130},
    {250, 200, 90},  {240, 190, 170}, {250, 230, 120}};

std::vector<uint8_t> role_colours(const BodyArrays& b) {
  const size_t vertices = b.positions.size() / 3;
  std::vector<uint8_t> rgb(3 * vertices);
  for (size_t v = 0; v < vertices; ++v) {
    const int32_t joint = b.influences ? b.influence_joints[v * b.influences] : -1;
    const int32_t role = joint >= 0 ? b.joints[joint].role : SEAT_ROLE_OTHER;
    const uint8_t* c = kRoleColours[role >= 0 && role < SEAT_ROLE_COUNT ? role : 0];
    std::copy(c, c + 3, &rgb[3 * v]);
  }
  return rgb;
}

}  // namespace

bool write_ply(const std::string& path, const BodyArrays& b, std::string* error) {
  return write_coloured_ply(path, b, role_colours(b), "colour = role of the dominant joint",
                            nullptr, error);
}

bool write_coloured_ply(const std::string& path, const BodyArrays& b,
                        const std::vector<uint8_t>& rgb, const std::string& comment,
                        const PlyScalar* scalar, std::string* error) {
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) {
    *error = "cannot write " + path;
    return false;
  }
  const size_t vertices = b.positions.size() / 3, faces = b.triangles.size() / 3;
  std::fprintf(f,
               "ply\nformat ascii 1.0\ncomment seat %s: %s\n"
               "element vertex %zu\nproperty float x\nproperty float y\nproperty float z\n"
               "property float nx\nproperty float ny\nproperty float nz\n"
               "property uchar red\nproperty uchar green\nproperty uchar blue\n",
               seat_version_string(), comment.c_str(), vertices);
  if (scalar) std::fprintf(f, "property float %s\n", scalar->name.c_str());
  std::fprintf(f, "element face %zu\nproperty list uchar uint vertex_indices\nend_header\n", faces);
  for (size_t v = 0; v < vertices; ++v) {
    const uint8_t* c = &rgb[3 * v];
    const double* p = &b.positions[3 * v];
    const double* n = &b.normals[3 * v];
    std::fprintf(f, "%.6f %.6f %.6f %.5f %.5f %.5f %u %u %u", p[0], p[1], p[2], n[0], n[1], n[2],
                 c[0], c[1], c[2]);
    if (scalar) std::fprintf(f, " %.6g", scalar->values[v]);
    std::fputc('\n', f);
  }
  for (size_t t = 0; t < faces; ++t) {
    std::fprintf(f, "3 %u %u %u\n", b.triangles[3 * t], b.triangles[3 * t + 1],
                 b.triangles[3 * t + 2]);
  }
  if (std::fclose(f) != 0) {
    *error = "cannot write " + path;
    return false;
  }
  return true;
}

bool write_picture(const std::string& path, const std::string& title, const BodyArrays& b,
                   std::string* error) {
  RenderMesh mesh;
  mesh.positions = b.positions.data();
  mesh.vertex_count = b.positions.size() / 3;
  mesh.triangles = b.triangles.data();
  mesh.triangle_count = b.triangles.size() / 3;
  std::vector<RenderSegment> bones;
  for (const seat_joint_t& j : b.joints) {
    RenderSegment s{
        {j.head[0], j.head[1], j.head[2]}, {j.tail[0], j.tail[1], j.tail[2]}, {200, 30, 30}};
    bones.push_back(s);
  }
  RenderOptions options;
  options.title = title.c_str();
  return render_png(path, {mesh}, bones, options, error);
}

}  // namespace seat_app
