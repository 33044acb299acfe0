// stage_stability: where in the pipeline a small rigid motion of the body
// grows (docs/stability.md). The manikin in a pose and shape is turned about
// its pelvis (or moved) inside the library's frame, and each stage is run on
// both bodies; each line gives the largest move of the stage's output taken
// back into the body's frame, over the motion's size.
//   stage_stability POSE [female stature mass] [degrees|-tMETRES|-nMETRES] [--same-importance]
//                   [--through-body] [--keep-normals]
#include <Eigen/Geometry>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "body/body_stats.h"
#include "body/manikin.h"
#include "body/mesh_geometry.h"
#include "body/pose_library.h"
#include "core/error.h"
#include "fit/advanced_template.h"
#include "fit/penetration_repair.h"
#include "importance/importance_settings.h"
#include "optimize/optimize_params.h"
#include "pipeline/stages.h"

namespace {

using seat::PosedBody;

struct Motion {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero(), translation = Eigen::Vector3d::Zero();
  double size = 0;
  Eigen::Vector3d apply(const Eigen::Vector3d& x) const {
    return pivot + rotation * (x - pivot) + translation;
  }
  Eigen::Vector3d back(const Eigen::Vector3d& x) const {
    return pivot + rotation.transpose() * (x - pivot - translation);
  }
};

double noise_amplitude = 0;
// --through-body: the importance map without self-cover (SEAT_IMPORTANCE_THROUGH_BODY).
bool through_body = false;
// --keep-normals: noise on the positions only (the normals the body's own).
bool keep_normals = false;
// No host: nothing reports, nothing cancels.
const seat::Progress kNone;

PosedBody moved(const PosedBody& body, Motion& m) {
  PosedBody out = body;
  uint64_t state = 0x5eed;
  auto noise = [&] {
    uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return 2.0 * static_cast<double>(z >> 11) / 9007199254740992.0 - 1.0;
  };
  for (size_t i = 0; i < out.positions.size(); ++i) {
    out.positions[i] = m.apply(body.positions[i]);
    if (noise_amplitude > 0) {
      for (int a = 0; a < 3; ++a) out.positions[i][a] += noise_amplitude * noise();
    }
    out.normals[i] = m.rotation * body.normals[i];
    m.size = std::max(m.size, (out.positions[i] - body.positions[i]).norm());
  }
  if (noise_amplitude > 0 && !keep_normals) {
    out.normals = seat::area_weighted_normal_sums(out.positions, out.triangles);
    for (Eigen::Vector3d& n : out.normals) n.normalize();
  }
  for (seat::Joint& j : out.joints) {
    j.head = m.apply(j.head);
    j.tail = m.apply(j.tail);
  }
  out.stats = seat::compute_body_stats(out, body.stats.mass_kg);
  return out;
}

double grid_move(const seat::SeatGrid& a, const seat::SeatGrid& b, const Motion& m) {
  if (a.vertices.size() != b.vertices.size()) return -1;
  double worst = 0;
  for (size_t i = 0; i < a.vertices.size(); ++i)
    worst = std::max(worst, (m.back(b.vertices[i]) - a.vertices[i]).norm());
  return worst;
}

void print_planes(const seat::SeatGrid& a, const seat::SeatGrid& b, const Motion& m) {
  for (size_t p = 0; p < a.planes.size() && p < b.planes.size(); ++p) {
    const Eigen::Vector3d n = m.rotation.transpose() * b.planes[p].normal;
    const double angle = std::atan2(n.cross(a.planes[p].normal).norm(), n.dot(a.planes[p].normal));
    const double offset = (m.back(b.planes[p].centre) - a.planes[p].centre).dot(a.planes[p].normal);
    std::printf("  plane %2zu part %d col %2d method %d/%d: angle %.3g rad, offset %.3g m\n", p,
                a.planes[p].part, a.planes[p].column, a.planes[p].method, b.planes[p].method, angle,
                offset);
  }
}

struct Run {
  PosedBody body;
  seat::ImportanceMap map;
  seat::SeatSettings settings;
};

Run prepare(const PosedBody& body) {
  Run r;
  r.body = body;
  seat_importance_params_t ip;
  seat_importance_params_init(&ip);
  if (through_body) ip.flags |= SEAT_IMPORTANCE_THROUGH_BODY;
  r.map = seat::compute_importance_map(body, seat::validate_importance_params(ip, body), kNone);
  seat_generate_params_t gp;
  seat_generate_params_init(&gp);
  r.settings.fit = seat::validate_generate_params(gp, body);
  r.settings.optimize = seat::validate_optimize_params(gp, body, r.settings.fit.min_edge_length);
  r.settings.metrics = seat::metrics_settings_for(body, r.settings.fit);
  return r;
}

void report(const char* stage, double move, const Motion& m) {
  std::printf("%-22s move %.3g m, ratio %.3g\n", stage, move, move / m.size);
}

void compare(Run& a, Run& b, const Motion& m) {
  double imp = 0, largest = 0;
  for (size_t v = 0; v < a.map.importance.size(); ++v) {
    imp = std::max(imp, std::abs(a.map.importance[v] - b.map.importance[v]));
    largest = std::max(largest, a.map.importance[v]);
  }
  std::printf("importance: largest change %.3g of the largest\n", imp / largest);
  const std::vector<double>& sa = a.settings.metrics.softness;
  const std::vector<double>& sb = b.settings.metrics.softness;
  seat::SeatGrid ta =
      seat::build_advanced_template(a.body, a.map.importance, sa, a.settings.fit, kNone);
  seat::SeatGrid tb =
      seat::build_advanced_template(b.body, b.map.importance, sb, b.settings.fit, kNone);
  report("template", grid_move(ta, tb, m), m);
  print_planes(ta, tb, m);
  {
    seat::SeatJudge j(a.body, a.map, a.settings.metrics, kNone);
    const seat::SeatMetrics mt = j.score(ta);
    std::printf("  template share %.4f cut %.3g mm validity %u SI %u\n", mt.supported_weight_share,
                1000 * mt.penetration, mt.validity, mt.self_intersecting_faces);
  }
  seat::push_faces_out_of_body(a.body, sa, ta, kNone);
  seat::push_faces_out_of_body(b.body, sb, tb, kNone);
  report("pushed out", grid_move(ta, tb, m), m);
  {
    seat::SeatJudge j(a.body, a.map, a.settings.metrics, kNone);
    const seat::SeatMetrics mt = j.score(ta);
    std::printf("  pushed-out share %.4f cut %.3g mm validity %u SI %u\n",
                mt.supported_weight_share, 1000 * mt.penetration, mt.validity,
                mt.self_intersecting_faces);
    double by_role[SEAT_ROLE_COUNT] = {0};
    for (size_t v = 0; v < mt.supported.size(); ++v)
      if (mt.supported[v])
        by_role[seat::dominant_role(a.body, v)] +=
            a.map.force[v].z() / (a.body.stats.mass_kg * 9.80665);
    std::printf("  by role:");
    for (int r = 0; r < SEAT_ROLE_COUNT; ++r)
      if (by_role[r] > 0.001) std::printf(" %d:%.3f", r, by_role[r]);
    std::printf("\n");
  }
  seat::SeatJudge ja(a.body, a.map, a.settings.metrics, kNone),
      jb(b.body, b.map, b.settings.metrics, kNone);
  seat::GeneratedSeat ga, gb;
  seat::finish_seat(a.body, a.map, a.settings, ta, true, ja, kNone, ga);
  seat::finish_seat(b.body, b.map, b.settings, tb, true, jb, kNone, gb);
  report("rings, armrests, cuts", grid_move(ga.grid, gb.grid, m), m);
  std::printf("  finished share %.4f / %.4f\n", ga.metrics.supported_weight_share,
              gb.metrics.supported_weight_share);
  std::printf("  cut %.3g mm at %llu / %.3g mm at %llu, validity %u / %u\n",
              1000 * ga.metrics.penetration, (unsigned long long)ga.metrics.penetrating_vertices,
              1000 * gb.metrics.penetration, (unsigned long long)gb.metrics.penetrating_vertices,
              ga.metrics.validity, gb.metrics.validity);
  seat::optimize_stage(a.settings, ja, kNone, ga);
  seat::optimize_stage(b.settings, jb, kNone, gb);
  std::printf("optimize status %u/%u iterations %u/%u\n", ga.optimize.status, gb.optimize.status,
              ga.optimize.iterations, gb.optimize.iterations);
  report("optimized", grid_move(ga.grid, gb.grid, m), m);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: stage_stability POSE [female stature mass] [degrees|-tM]\n");
    return 2;
  }
  seat::ManikinInput in;
  in.pose = std::atoi(argv[1]);
  if (argc >= 5) {
    in.female = std::atof(argv[2]);
    in.stature_m = std::atof(argv[3]);
    in.mass_kg = std::atof(argv[4]);
  }
  const std::string amount = argc >= 6 ? argv[5] : "0.001";
  bool same_importance = false;
  for (int i = 6; i < argc; ++i) {
    same_importance = same_importance || std::strcmp(argv[i], "--same-importance") == 0;
    through_body = through_body || std::strcmp(argv[i], "--through-body") == 0;
    keep_normals = keep_normals || std::strcmp(argv[i], "--keep-normals") == 0;
  }
  const PosedBody base = seat::make_manikin(in);
  Motion m;
  for (const seat::Joint& j : base.joints)
    if (j.role == SEAT_ROLE_PELVIS) m.pivot = j.head;
  if (amount.rfind("-n", 0) == 0) {
    noise_amplitude = std::atof(amount.c_str() + 2);
  } else if (amount.rfind("-t", 0) == 0) {
    m.translation = std::atof(amount.c_str() + 2) * Eigen::Vector3d(0.8, 0.48, 0.36);
  } else {
    m.rotation =
        Eigen::AngleAxisd(std::atof(amount.c_str()) * M_PI / 180, Eigen::Vector3d(0, 0.6, 0.8))
            .toRotationMatrix();
  }
  try {
    Run a = prepare(base);
    Run b = prepare(moved(base, m));
    if (same_importance) b.map = a.map;
    compare(a, b, m);
  } catch (const seat::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
