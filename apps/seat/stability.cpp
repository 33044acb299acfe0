#include "stability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fixture_reader.h"

namespace seat_app {
namespace {

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<Vec3, 3>;

constexpr double kPi = 3.14159265358979323846;
// A direction along no axis and no symmetry of the body (unit: 0.8^2 +
// 0.48^2 + 0.36^2 = 1), for the translations; the rotations turn about an
// axis between the lateral and the vertical one, so they both pitch and yaw.
constexpr Vec3 kTranslation = {0.8, 0.48, 0.36};
constexpr Vec3 kRotationAxis = {0.0, 0.6, 0.8};
constexpr uint64_t kNoiseSeed = 0x5eedULL;

Mat3 identity() { return {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}; }

// Rodrigues' formula about a unit axis.
Mat3 rotation(const Vec3& k, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  return {{{c + t * k[0] * k[0], t * k[0] * k[1] - s * k[2], t * k[0] * k[2] + s * k[1]},
           {t * k[0] * k[1] + s * k[2], c + t * k[1] * k[1], t * k[1] * k[2] - s * k[0]},
           {t * k[0] * k[2] - s * k[1], t * k[1] * k[2] + s * k[0], c + t * k[2] * k[2]}}};
}

// SplitMix64 (Steele, Lea & Flood 2014), to [-1, 1).
double noise(uint64_t& state) {
  uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return 2.0 * static_cast<double>(z >> 11) / 9007199254740992.0 - 1.0;
}

// pivot + R (x - pivot) + translation, in place; returns how far x moved.
double move_point(const MovedBody& m, double* x) {
  Vec3 d, out;
  for (int a = 0; a < 3; ++a) d[a] = x[a] - m.pivot[a];
  double moved = 0;
  for (int a = 0; a < 3; ++a) {
    out[a] = m.pivot[a] + m.rotation[a][0] * d[0] + m.rotation[a][1] * d[1] +
             m.rotation[a][2] * d[2] + m.translation[a];
    moved += (out[a] - x[a]) * (out[a] - x[a]);
  }
  std::copy(out.begin(), out.end(), x);
  return std::sqrt(moved);
}

void move_rigidly(MovedBody& m) {
  BodyArrays& b = m.arrays;
  for (size_t i = 0; i + 2 < b.positions.size(); i += 3)
    m.size = std::max(m.size, move_point(m, &b.positions[i]));
  for (seat_joint_t& j : b.joints) {
    move_point(m, j.head);
    move_point(m, j.tail);
  }
}

void add_noise(MovedBody& m, double amplitude) {
  uint64_t state = kNoiseSeed;
  std::vector<double>& x = m.arrays.positions;
  for (size_t i = 0; i + 2 < x.size(); i += 3) {
    double moved = 0;
    for (int a = 0; a < 3; ++a) {
      const double d = amplitude * noise(state);
      x[i + a] += d;
      moved += d * d;
    }
    m.size = std::max(m.size, std::sqrt(moved));
  }
}

// The metrics a user reads, compared relative to the unmoved seat's.
struct NamedMetric {
  const char* name;
  double seat_metrics_t::*field;
};
constexpr NamedMetric kMetrics[] = {
    {"TS", &seat_metrics_t::total_support},
    {"wt", &seat_metrics_t::supported_weight_share},
    {"area", &seat_metrics_t::contact_area_m2},
    {"mean", &seat_metrics_t::contact_mean_pressure_pa},
    {"peak", &seat_metrics_t::contact_peak_pressure_pa},
    {"VE", &seat_metrics_t::visual_error_after},
};

std::string decision(const char* what, const std::string& from, const std::string& to) {
  return std::string(what) + " " + from + "->" + to;
}

void compare_decisions(const SeatRun& a, const SeatRun& b, SeatChange& out) {
  const seat_metrics_t &ma = a.metrics, &mb = b.metrics;
  if (ma.rows != mb.rows)
    out.flips.push_back(decision("rows", std::to_string(ma.rows), std::to_string(mb.rows)));
  if (ma.structure != mb.structure) {
    out.flips.push_back(
        decision("structure", structure_code(ma.structure), structure_code(mb.structure)));
  }
  if (a.rows != b.rows || a.cols != b.cols) {
    out.flips.push_back(decision("grid", std::to_string(a.rows) + "x" + std::to_string(a.cols),
                                 std::to_string(b.rows) + "x" + std::to_string(b.cols)));
  }
  if (ma.surface_status != mb.surface_status) {
    out.flips.push_back(decision("surface", surface_status_name(ma.surface_status),
                                 surface_status_name(mb.surface_status)));
  }
  if (ma.optimize_status != mb.optimize_status) {
    out.flips.push_back(decision("optimize", optimize_status_name(ma.optimize_status),
                                 optimize_status_name(mb.optimize_status)));
  }
  const size_t planes = std::min(a.planes.size(), b.planes.size());
  for (size_t p = 0; p < planes; ++p) {
    if (a.planes[p].method == b.planes[p].method) continue;
    char what[32];
    std::snprintf(what, sizeof what, "plane %zu", p);
    out.flips.push_back(
        decision(what, fit_method_name(a.planes[p].method), fit_method_name(b.planes[p].method)));
  }
}

}  // namespace

std::vector<Perturbation> stability_perturbations() {
  using K = Perturbation::Kind;
  return {{K::kTranslate, "t1nm", 1e-9}, {K::kTranslate, "t1um", 1e-6},
          {K::kTranslate, "t1mm", 1e-3}, {K::kRotate, "r0.001", 0.001},
          {K::kRotate, "r0.1", 0.1},     {K::kNoise, "n1um", 1e-6}};
}

StableBody stable_body(const seat_body_t* body) {
  StableBody out;
  out.arrays = read_body(body);
  for (const seat_joint_t& j : out.arrays.joints) {
    if (j.role != SEAT_ROLE_PELVIS) continue;
    std::copy(j.head, j.head + 3, out.pivot.begin());
    break;
  }
  return out;
}

std::array<double, 3> MovedBody::back(const double* x) const {
  Vec3 d, out;
  for (int a = 0; a < 3; ++a) d[a] = x[a] - pivot[a] - translation[a];
  for (int a = 0; a < 3; ++a)
    out[a] = pivot[a] + rotation[0][a] * d[0] + rotation[1][a] * d[1] + rotation[2][a] * d[2];
  return out;
}

MovedBody move_body(const StableBody& body, const Perturbation& p) {
  MovedBody m;
  m.arrays = body.arrays;
  m.pivot = body.pivot;
  m.rotation = identity();
  if (p.amount == 0) return m;
  switch (p.kind) {
    case Perturbation::Kind::kTranslate:
      for (int a = 0; a < 3; ++a) m.translation[a] = p.amount * kTranslation[a];
      move_rigidly(m);
      break;
    case Perturbation::Kind::kRotate:
      m.rotation = rotation(kRotationAxis, p.amount * kPi / 180.0);
      move_rigidly(m);
      break;
    case Perturbation::Kind::kNoise:
      add_noise(m, p.amount);
      break;
  }
  return m;
}

seat_status_t create_body(seat_context_t* ctx, const BodyArrays& b, seat_body_t** out) {
  std::vector<int32_t> parents, roles;
  std::vector<double> heads, tails;
  for (const seat_joint_t& j : b.joints) {
    parents.push_back(j.parent);
    roles.push_back(j.role);
    heads.insert(heads.end(), j.head, j.head + 3);
    tails.insert(tails.end(), j.tail, j.tail + 3);
  }
  const size_t v = b.positions.size() / 3, joints = b.joints.size();
  const int32_t k = static_cast<int32_t>(b.influences);
  seat_body_desc_t d;
  seat_body_desc_init(&d);
  d.positions = seat_array_view(b.positions.data(), v, SEAT_SCALAR_F64, 3);
  d.triangles = seat_array_view(b.triangles.data(), b.triangles.size() / 3, SEAT_SCALAR_U32, 3);
  d.skin_weights = seat_array_view(b.influence_weights.data(), v, SEAT_SCALAR_F64, k);
  d.skin_joints = seat_array_view(b.influence_joints.data(), v, SEAT_SCALAR_I32, k);
  d.joint_parents = seat_array_view(parents.data(), joints, SEAT_SCALAR_I32, 1);
  d.joint_roles = seat_array_view(roles.data(), joints, SEAT_SCALAR_I32, 1);
  d.joint_heads = seat_array_view(heads.data(), joints, SEAT_SCALAR_F64, 3);
  d.joint_tails = seat_array_view(tails.data(), joints, SEAT_SCALAR_F64, 3);
  d.mass_kg = b.stats.mass_kg;
  return seat_body_create(ctx, &d, out);
}

SeatChange compare_seats(const SeatRun& base, const SeatRun& moved, const MovedBody& how) {
  SeatChange out;
  if (base.status != moved.status) {
    out.flips.push_back(moved.status == SEAT_OK ? "seated" : "refused");
    return out;
  }
  if (base.status != SEAT_OK) return out;
  compare_decisions(base, moved, out);
  for (const NamedMetric& m : kMetrics) {
    const double a = base.metrics.*m.field, b = moved.metrics.*m.field;
    const double change = std::abs(b - a) / std::max(std::abs(a), 1e-300);
    if (a == b || change <= out.metric) continue;
    out.metric = change;
    out.metric_name = m.name;
  }
  if (base.vertices.size() != moved.vertices.size()) return out;
  out.compared = true;
  for (size_t i = 0; i + 2 < base.vertices.size(); i += 3) {
    const Vec3 x = how.back(&moved.vertices[i]);
    double d = 0;
    for (int a = 0; a < 3; ++a) d += (x[a] - base.vertices[i + a]) * (x[a] - base.vertices[i + a]);
    out.move = std::max(out.move, std::sqrt(d));
  }
  return out;
}

}  // namespace seat_app
