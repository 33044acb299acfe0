// The Winkler elastic bed (Winkler 1867; docs/metrics.md, "Elastic
// bed"): damped Newton on the 6-D potential, re-linearised between passes,
// with Coulomb friction holding the body where it sits or sliding it at
// friction's limit ("Friction").
#include "metrics/elastic_bed.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/checked_fill.h"
#include "core/error.h"

namespace seat {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// Balance to 1e-9 of M g (and of M g x 1 m): far below anything the metrics
// report, far above the rounding of a sum over ~10^4 springs.
constexpr double kTolerance = 1e-9;
// What a pass that stopped at the rounding floor of U must still reach to
// count as balanced.
constexpr double kAcceptable = 1e-6;
constexpr double kArmijo = 1e-4;
constexpr int kMaxHalvings = 40;
// A Newton step that promises less than this share of U's size is below
// U's rounding, so Armijo cannot judge it: the step is taken when it lowers
// the force imbalance instead.
constexpr double kRoundingGain = 1e-13;
// A step moves the body at most this far: the linearised distances are
// trusted over a few centimetres, and a body with nothing under it falls in
// steps until it meets the seat or runs away.
constexpr double kStepTranslation = 0.05;
constexpr double kStepRotation = 0.1;
// Levenberg regularisation: kRegularisation times the all-springs-active
// diagonal, floored at kFreeFloor of its largest entry (rotations measured
// over 1 m, so both kinds of entry are N/m). Negligible where active springs
// fix a direction; where none do (sliding on a flat seat, spinning about the
// vertical) it keeps rounding noise in the gradient from moving the body,
// while a real unbalanced force there still gives a step far past the cap.
constexpr double kRegularisation = 1e-6;
constexpr double kFreeFloor = 1e-3;
// Motion below this (metres, radians) in a pass: the distances already fit
// the pose, no further pass can change the answer.
constexpr double kStill = 1e-7;

struct Spring {
  double d;           // signed distance, positive on the body side
  Eigen::Vector3d m;  // support direction (unit), the distance's gradient
  Eigen::Vector3d q;  // r x m
  double k, a, w;     // stiffness, area, w = k a
  uint32_t vertex, triangle;
  Eigen::Vector3d point;  // the closest seat point when measured
};

struct Pose {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   // of the centre of mass
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // about it
};

// How friction acts on the body (docs/metrics.md, "Friction"): not at all;
// holding it where it sits (it sinks and tips about the pivot, the centre
// of pressure); or at Coulomb's limit, a constant force against the slide.
enum class Grip { kNone, kStick, kSlip };

// What a pass lets the body do: the motions it may take (1) or that
// friction holds (0), and the external loads besides its weight's pull
// down: friction's force at the pivot and gravity's torque about it.
struct BedMode {
  Vector6d free = Vector6d::Ones();
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
};

Eigen::Matrix3d rotation_of(const Eigen::Vector3d& theta) {
  const double angle = theta.norm();
  if (angle == 0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, theta / angle).toRotationMatrix();
}

double angle_of(const Eigen::Matrix3d& r) { return Eigen::AngleAxisd(r).angle(); }

struct BedInput {
  const std::vector<Eigen::Vector3d>& positions;
  const std::vector<double>& stiffness;
  const std::vector<double>& area;
  const Eigen::Vector3d& centre;
  const SeatSurface& surface;
  const BodyProximity& proximity;
  const ElasticBedSettings& settings;
  const Progress& progress;
};

// m is the closest face's normal where the closest point is inside a face,
// as docs/metrics.md, "Elastic bed", has it. Where it is on an edge or a corner (the seat's
// open rim, a crease) the face normal is not how the distance changes, and
// the linearised bed would press on vertices that merely pass beside the
// seat; there m is the distance's gradient, along x - q.
Spring make_spring(const BedInput& in, uint32_t v, const Eigen::Vector3d& x,
                   const Eigen::Vector3d& centre, const SurfaceHit& hit, bool inside) {
  const uint32_t triangle = hit.triangle;
  const double distance = std::sqrt(hit.squared_distance);
  Spring sp;
  sp.d = inside ? -distance : distance;
  sp.m = in.surface.normal(triangle);
  if (hit.feature != TriangleFeature::kFace && distance > 1e-9)
    sp.m = (inside ? hit.point - x : x - hit.point) / distance;
  sp.q = (x - centre).cross(sp.m);
  sp.k = in.stiffness[v] > 0 ? in.stiffness[v] : in.settings.default_stiffness;
  sp.a = in.area[v];
  sp.w = sp.k * sp.a;
  sp.vertex = v;
  sp.triangle = triangle;
  sp.point = hit.point;
  return sp;
}

// The first pass, at the body's own pose: the proximity has every distance
// (a vertex inside the seat deeper than the band is left out: the seat then
// cuts through the body, which the penetration reports).
std::vector<Spring> first_springs(const BedInput& in) {
  const double band = in.settings.band;
  std::vector<uint32_t> band_vertices;
  band_vertices.reserve(in.positions.size());  // reserved, not grown: see later_springs
  for (uint32_t v = 0; v < in.positions.size(); ++v) {
    in.progress.check_every(v);
    if (in.proximity.found(v) && in.proximity.distance(v) <= band && in.area[v] > 0)
      band_vertices.push_back(v);
  }
  std::vector<Spring> springs;
  springs.reserve(band_vertices.size());
  for (uint32_t v : band_vertices) {
    in.progress.check_every(springs.size());
    const SurfaceHit hit = in.surface.closest_on(in.positions[v], in.proximity.triangle(v));
    springs.push_back(make_spring(in, v, in.positions[v], in.centre, hit, in.proximity.inside(v)));
  }
  return springs;
}

// What the bed knows of every vertex between passes, at the pose the last
// pass measured it in: bounds that stay valid as the body moves, because
// distances are 1-Lipschitz, so a vertex that moved by u has a signed
// distance of at least signed_low - u, and cannot have crossed the surface
// (so keeps its inside state) while it moved less than its distance.
struct Track {
  std::vector<double> signed_low;  // lower bound on the signed distance
  std::vector<double> clear;       // lower bound on the unsigned distance
  std::vector<uint8_t> inside;
  std::vector<double> lever;  // |x - c|, which a rigid motion keeps
  Pose pose;                  // where these hold
};

Track start_track(const BedInput& in) {
  const size_t n = in.positions.size();
  Track t;
  assign_checked(t.signed_low, n, 0.0, in.progress);
  assign_checked(t.clear, n, 0.0, in.progress);
  assign_checked<uint8_t>(t.inside, n, 0, in.progress);
  assign_checked(t.lever, n, 0.0, in.progress);
  for (size_t v = 0; v < n; ++v) {
    in.progress.check_every(v);
    t.lever[v] = (in.positions[v] - in.centre).norm();
    const double d = in.proximity.distance(v);
    t.inside[v] = in.proximity.inside(v);
    t.clear[v] = d;
    // An inside vertex the proximity did not reach is deeper than the band.
    t.signed_low[v] = !t.inside[v]            ? d
                      : in.proximity.found(v) ? -d
                                              : -std::numeric_limits<double>::infinity();
  }
  return t;
}

// Vertex v has no seat point within reach: it is outside where the reach
// held every depth its bound allows; else it is farther than the band on a
// side not known, which has no spring either way (as in the first pass), and
// is measured again.
void mark_unreached(Track& track, uint32_t v, double reach) {
  const bool unknown = -track.signed_low[v] > reach;
  track.signed_low[v] = unknown ? -std::numeric_limits<double>::infinity() : reach;
  track.clear[v] = unknown ? 0.0 : reach;
  track.inside[v] = 0;
}
// A vertex a later pass searches in a proximity of its own (FarVertex's
// reach: how far).
struct FarVertex {
  uint32_t vertex;
  double reach;
  bool kept;
  double near;  // within this of the seat it is a spring
};

// A later pass, at a moved pose (the last one's plus `step`): springs for
// the vertices now inside the seat (to the band's depth, as in the first
// pass) or within `later` of it. The step moved vertex v by at most
// |t| + |theta| |x_v - c|; one that cannot be that close by its bounds is not
// even moved. The others are searched out to max(later, -signed_low), which
// holds any depth they can have reached. Vertices still within their first
// cell's reach use its list; the rest (a body that moved far) get a
// proximity of their own.
std::vector<Spring> later_springs(const BedInput& in, const Pose& pose, const Vector6d& step,
                                  double later, Track& track) {
  std::vector<Spring> springs;
  springs.reserve(in.positions.size());  // a bound, reserved rather than grown: see far below
  const Eigen::Vector3d moved_centre = in.centre + pose.translation;
  const Eigen::Vector3d last_centre = in.centre + track.pose.translation;
  const double floor_z = in.surface.floor_z();
  const double band = in.settings.band;
  // Reserved, not grown: a growing array is copied into fresh memory, in one
  // piece no cancel point can divide (docs/cancel.md).
  std::vector<FarVertex> far;
  std::vector<Eigen::Vector3d> far_positions;
  far.reserve(in.positions.size());
  far_positions.reserve(in.positions.size());
  double far_reach = later;
  // Settles vertex v at x from hit (the closest within reach, or none).
  auto settle = [&](uint32_t v, const Eigen::Vector3d& x, const SurfaceHit& hit, double reach,
                    bool kept, double near) {
    if (!hit.found() || hit.squared_distance > reach * reach) {
      mark_unreached(track, v, reach);
      return;
    }
    const double d = std::sqrt(hit.squared_distance);
    const bool inside =
        kept ? track.inside[v] != 0 : in.surface.inside(x, hit) || in.surface.in_ground(x);
    track.signed_low[v] = inside ? -d : d;
    track.clear[v] = d;
    track.inside[v] = inside;
    if (inside || d <= near) springs.push_back(make_spring(in, v, x, moved_centre, hit, inside));
  };
  const double step_t = step.head<3>().norm(), step_theta = step.tail<3>().norm();
  for (uint32_t v = 0; v < in.positions.size(); ++v) {
    in.progress.check_every(v);
    if (!(in.area[v] > 0)) continue;
    // The cheap bound settles the far vertices; the rest are moved exactly.
    const double most = step_t + step_theta * track.lever[v];
    // The next pass may move v as far as the last one did: within that it
    // can meet the seat, so it needs a spring.
    const double near = std::min(band, std::max(later, most));
    if (track.signed_low[v] - most > near) {
      track.signed_low[v] -= most;
      track.clear[v] -= most;
      continue;
    }
    const Eigen::Vector3d& x0 = in.positions[v];
    const Eigen::Vector3d x = moved_centre + pose.rotation * (x0 - in.centre);
    const Eigen::Vector3d last = last_centre + track.pose.rotation * (x0 - in.centre);
    const double moved = (x - last).norm();
    track.signed_low[v] -= moved;
    track.clear[v] -= moved;
    const bool kept =
        in.surface.closed() && track.clear[v] > 1e-9 && (x.z() < floor_z) == (last.z() < floor_z);
    if (!kept) track.clear[v] = std::min(track.clear[v], 0.0);
    if (track.signed_low[v] > near) continue;
    // Deeper than the band is left out, as in the first pass; but a bound
    // that a large motion lowered past the band is not a depth.
    const double reach = std::min(band, std::max(near, -track.signed_low[v]));
    SurfaceHit hit;
    if (in.proximity.closest_moved(v, x, reach * reach, hit)) {
      settle(v, x, hit, reach, kept, near);
    } else {
      far.push_back({v, reach, kept, near});
      far_positions.push_back(x);
      far_reach = std::max(far_reach, reach);
    }
  }
  if (!far.empty()) {
    const BodyProximity local(in.surface, far_positions, far_reach, 0.0, in.progress);
    for (size_t k = 0; k < far.size(); ++k) {
      in.progress.check_every(k);
      const SurfaceHit hit = local.found(k)
                                 ? in.surface.closest_on(far_positions[k], local.triangle(k))
                                 : SurfaceHit{};
      settle(far[k].vertex, far_positions[k], hit, far[k].reach, far[k].kept, far[k].near);
    }
  }
  track.pose = pose;
  return springs;
}

double penetration(const Spring& sp, const Vector6d& xi) {
  return -sp.d - sp.m.dot(xi.head<3>()) - sp.q.dot(xi.tail<3>());
}

struct Linearisation {
  double u = 0;      // U(xi)
  double scale = 0;  // the size of U's terms, for its rounding
  Vector6d g = Vector6d::Zero();
  Matrix6d h = Matrix6d::Zero();
};

// U(xi), its gradient and its (semismooth) Hessian. The Hessian's blocks
// sum w m m^T, w q m^T and w q q^T: 21 products a spring instead of 36.
Linearisation potential(const std::vector<Spring>& springs, double weight, const Vector6d& xi,
                        const BedMode& mode, const Progress& progress) {
  Linearisation l;
  // -M g . t with g = (0, 0, -9.81), less the external loads' work
  const double work = mode.force.dot(xi.head<3>()) + mode.torque.dot(xi.tail<3>());
  l.u = weight * xi.z() - work;
  l.scale = std::abs(l.u);
  l.g.z() = weight;
  const Eigen::Vector3d t = xi.head<3>(), theta = xi.tail<3>();
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
  double mm[6] = {0, 0, 0, 0, 0, 0}, qq[6] = {0, 0, 0, 0, 0, 0};
  Eigen::Matrix3d qm = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < springs.size(); ++i) {
    progress.check_every(i);
    const Spring& sp = springs[i];
    const double delta = -sp.d - sp.m.dot(t) - sp.q.dot(theta);
    if (delta <= 0) continue;
    const double wd = sp.w * delta;
    l.u += 0.5 * wd * delta;
    force += wd * sp.m;
    torque += wd * sp.q;
    const Eigen::Vector3d wm = sp.w * sp.m;
    mm[0] += wm.x() * sp.m.x();
    mm[1] += wm.x() * sp.m.y();
    mm[2] += wm.x() * sp.m.z();
    mm[3] += wm.y() * sp.m.y();
    mm[4] += wm.y() * sp.m.z();
    mm[5] += wm.z() * sp.m.z();
    const Eigen::Vector3d wq = sp.w * sp.q;
    qq[0] += wq.x() * sp.q.x();
    qq[1] += wq.x() * sp.q.y();
    qq[2] += wq.x() * sp.q.z();
    qq[3] += wq.y() * sp.q.y();
    qq[4] += wq.y() * sp.q.z();
    qq[5] += wq.z() * sp.q.z();
    qm.noalias() += wq * sp.m.transpose();
  }
  l.scale += l.u - weight * xi.z() + work;
  l.g.head<3>() -= force + mode.force;
  l.g.tail<3>() -= torque + mode.torque;
  Eigen::Matrix3d a, c;
  a << mm[0], mm[1], mm[2], mm[1], mm[3], mm[4], mm[2], mm[4], mm[5];
  c << qq[0], qq[1], qq[2], qq[1], qq[3], qq[4], qq[2], qq[4], qq[5];
  l.h << a, qm.transpose(), qm, c;
  // A held motion takes no step: its row is the identity, its gradient 0.
  for (int i = 0; i < 6; ++i) {
    if (mode.free(i) != 0) continue;
    l.g(i) = 0;
    l.h.row(i).setZero();
    l.h.col(i).setZero();
    l.h(i, i) = 1;
  }
  return l;
}

bool balanced(const Vector6d& g, double weight, double tolerance) {
  return g.head<3>().norm() <= tolerance * weight && g.tail<3>().norm() <= tolerance * weight;
}

struct PassOutcome {
  Vector6d xi = Vector6d::Zero();
  uint32_t iterations = 0;
  bool held = false;
  bool ran_away = false;
};

bool runs_away(const Pose& pose, const Vector6d& xi, const ElasticBedSettings& s) {
  const Eigen::Vector3d t = pose.translation + xi.head<3>();
  if (t.norm() > s.max_translation) return true;
  return angle_of(rotation_of(xi.tail<3>()) * pose.rotation) > s.max_rotation;
}

PassOutcome minimise(const std::vector<Spring>& springs, double weight, const Pose& pose,
                     const BedMode& mode, const ElasticBedSettings& s, const Progress& progress) {
  PassOutcome out;
  // The all-active diagonal: the scale of each direction's stiffness, in its
  // own units (N/m for translations, N m for rotations).
  Vector6d scale = Vector6d::Zero();
  for (size_t i = 0; i < springs.size(); ++i) {
    progress.check_every(i);
    const Spring& sp = springs[i];
    Vector6d a;
    a << sp.m, sp.q;
    scale += sp.w * a.cwiseAbs2();
  }
  const double largest = scale.maxCoeff();
  if (!(largest > 0)) return out;  // no spring: nothing can hold the body
  scale.array() += kFreeFloor * largest;
  progress.check();

  Linearisation now = potential(springs, weight, out.xi, mode, progress);
  while (out.iterations < s.max_newton_iterations) {
    progress.check();
    if (balanced(now.g, weight, kTolerance)) {
      out.held = true;
      return out;
    }
    ++out.iterations;
    Vector6d step = Vector6d::Zero();
    bool solved = false;
    for (double lambda = kRegularisation; lambda <= 1.0 && !solved; lambda *= 1e3) {
      Matrix6d damped = now.h;
      damped.diagonal() += lambda * scale;
      const Eigen::LDLT<Matrix6d> ldlt(damped);
      if (ldlt.info() != Eigen::Success) continue;
      step = ldlt.solve(-now.g);
      solved = step.allFinite() && now.g.dot(step) < 0;
    }
    if (!solved) break;
    const double t_norm = step.head<3>().norm(), r_norm = step.tail<3>().norm();
    double cap = 1.0;
    if (t_norm > kStepTranslation) cap = std::min(cap, kStepTranslation / t_norm);
    if (r_norm > kStepRotation) cap = std::min(cap, kStepRotation / r_norm);
    step *= cap;

    const double slope = now.g.dot(step);
    bool accepted = false;
    if (-slope < kRoundingGain * now.scale) {
      // Below U's rounding: keep the full step only if it reduces the
      // imbalance; otherwise this is as balanced as doubles allow.
      const Linearisation trial = potential(springs, weight, out.xi + step, mode, progress);
      if (trial.g.norm() < now.g.norm()) {
        out.xi += step;
        now = trial;
        accepted = true;
      }
    } else {
      // Trials carry their gradient and Hessian: the full Newton step is
      // nearly always accepted, and then they serve the next iteration.
      double alpha = 1.0;
      for (int halving = 0; halving < kMaxHalvings && !accepted; ++halving, alpha *= 0.5) {
        const Linearisation trial =
            potential(springs, weight, out.xi + alpha * step, mode, progress);
        if (trial.u <= now.u + kArmijo * alpha * slope) {
          out.xi += alpha * step;
          now = trial;
          accepted = true;
        }
      }
    }
    if (!accepted) break;
    if (runs_away(pose, out.xi, s)) {
      out.ran_away = true;
      return out;
    }
  }
  out.held = balanced(now.g, weight, kAcceptable);
  return out;
}

// What the springs carry at xi: the metrics, and the imbalance left in the
// motions the body may take (friction takes up the held ones).
void report(const std::vector<Spring>& springs, double weight, const Vector6d& xi,
            const BedMode& mode, const Progress& progress, ElasticBedResult& out,
            double& force_residual, double& torque_residual) {
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
  out.load = out.area = out.peak_pressure = 0;
  out.contacts.clear();
  // Reserved, not grown: a grown array is copied in one piece (docs/cancel.md).
  out.contacts.reserve(springs.size());
  for (size_t i = 0; i < springs.size(); ++i) {
    progress.check_every(i);
    const Spring& sp = springs[i];
    const double delta = penetration(sp, xi);
    if (delta <= 0) continue;
    const double p = sp.k * delta;
    const double f = p * sp.a;
    out.contacts.push_back({sp.vertex, sp.triangle, sp.point, p, sp.a});
    out.load += f;
    out.area += sp.a;
    out.peak_pressure = std::max(out.peak_pressure, p);
    force += f * sp.m;
    torque += f * sp.q;
  }
  out.mean_pressure = out.area > 0 ? out.load / out.area : 0.0;
  out.weight_share = weight > 0 ? force.z() / weight : 0.0;
  force_residual =
      (force + mode.force - Eigen::Vector3d(0, 0, weight)).cwiseProduct(mode.free.head<3>()).norm();
  torque_residual = (torque + mode.torque).cwiseProduct(mode.free.tail<3>()).norm();
}

// The body's point where a spring presses: its vertex as measured (the
// seat point lies off it along m, by the depth; friction acts on the body).
Eigen::Vector3d body_point(const Spring& sp) { return sp.point + sp.d * sp.m; }

// Where friction holds the body: the centre of pressure of the springs
// loaded at the pass's start, or, with none loaded yet (a body above the
// seat), of the body points within 1 cm of the nearest, by stiffness.
Eigen::Vector3d pivot_of(const std::vector<Spring>& springs, const Progress& progress) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double weights = 0, nearest = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < springs.size(); ++i) {
    progress.check_every(i);
    const Spring& sp = springs[i];
    if (sp.d < 0) {
      sum += -sp.d * sp.w * body_point(sp);
      weights += -sp.d * sp.w;
    }
    nearest = std::min(nearest, sp.d);
  }
  if (weights > 0) return sum / weights;
  for (size_t i = 0; i < springs.size(); ++i) {
    progress.check_every(i);
    const Spring& sp = springs[i];
    if (sp.d > nearest + 0.01) continue;
    sum += sp.w * body_point(sp);
    weights += sp.w;
  }
  return weights > 0 ? Eigen::Vector3d(sum / weights) : Eigen::Vector3d::Zero();
}

// Without friction the body turns about its centre of mass.
Eigen::Vector3d pivot_for(Grip grip, const Eigen::Vector3d& centre,
                          const std::vector<Spring>& springs, const Progress& progress) {
  return grip == Grip::kNone ? centre : pivot_of(springs, progress);
}

// With friction the body turns about the pivot, not about its centre of
// mass: each spring's lever moves there, and gravity gains a torque about
// it. Sticking, friction holds the pivot's horizontal motion; slipping, it
// pushes there with mu M g along `slip` (friction's direction on the body);
// either way it holds the turn about the vertical.
BedMode grip_about(Grip grip, const Eigen::Vector3d& pivot, const Eigen::Vector3d& centre,
                   double weight, double mu, const Eigen::Vector3d& slip, const Progress& progress,
                   std::vector<Spring>& springs) {
  BedMode mode;
  if (grip == Grip::kNone) return mode;
  mode.free << (grip == Grip::kSlip ? 1 : 0), (grip == Grip::kSlip ? 1 : 0), 1, 1, 1, 0;
  const Eigen::Vector3d arm = centre - pivot;
  for (size_t i = 0; i < springs.size(); ++i) {
    progress.check_every(i);
    springs[i].q += arm.cross(springs[i].m);
  }
  mode.torque = arm.cross(Eigen::Vector3d(0, 0, -weight));
  if (grip == Grip::kSlip) mode.force = mu * weight * slip;
  return mode;
}

// What friction must do to hold the body where the springs at xi leave it:
// take up their horizontal force and their turn about the vertical through
// the pivot. Coulomb's limit on the whole contact: the force within mu times
// the vertical load, the turn within mu times the load's lever about the
// pivot.
struct Friction {
  double share = 0;                                        // |horizontal force| / vertical load
  double force = std::numeric_limits<double>::infinity();  // of Coulomb's limit
  double turn = std::numeric_limits<double>::infinity();   // likewise
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();     // friction's, on the body
};

Friction friction_needed(const std::vector<Spring>& springs, const Vector6d& xi,
                         const Eigen::Vector3d& pivot, double mu, const Progress& progress) {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  double turn = 0, lever = 0;
  for (size_t i = 0; i < springs.size(); ++i) {
    progress.check_every(i);
    const Spring& sp = springs[i];
    const double f = sp.w * penetration(sp, xi);
    if (f <= 0) continue;
    force += f * sp.m;
    turn += f * sp.q.z();
    lever += f * (body_point(sp) - pivot).head<2>().norm();
  }
  Friction out;
  if (!(force.z() > 0) || !(mu > 0)) return out;
  const double sideways = force.head<2>().norm();
  out.share = sideways / force.z();
  out.force = out.share / mu;
  out.turn = turn == 0 ? 0.0 : std::abs(turn) / (mu * lever);
  if (sideways > 0) out.direction = Eigen::Vector3d(-force.x(), -force.y(), 0) / sideways;
  return out;
}

// The motion xi about `pivot` as the centre of mass's: a body point x moves
// to pivot + t + R (x - pivot).
Vector6d about_centre(const Vector6d& xi, const Eigen::Vector3d& pivot,
                      const Eigen::Vector3d& centre) {
  Vector6d out = xi;
  out.head<3>() += (rotation_of(xi.tail<3>()) - Eigen::Matrix3d::Identity()) * (centre - pivot);
  return out;
}

// Friction's verdict on a balanced pass: sticking must keep both within
// the limit; slipping is at the force's limit by construction.
bool friction_holds(Grip grip, const Friction& f) {
  if (grip == Grip::kNone) return true;
  return f.turn <= 1.0 && (grip == Grip::kSlip || f.force <= 1.0);
}

// The passes of one grip: each minimises U at the springs measured where
// the last one left the body, then moves it there.
ElasticBedResult settle_passes(const BedInput& in, double weight, Grip grip,
                               const Eigen::Vector3d& slip, Friction& friction) {
  const ElasticBedSettings& settings = in.settings;
  ElasticBedResult out;
  Pose pose;
  Track track = start_track(in);
  Vector6d step = Vector6d::Zero();  // the last pass's motion, of the centre of mass
  for (uint32_t pass = 0; pass < std::max(1u, settings.passes); ++pass) {
    std::vector<Spring> springs =
        pass == 0 ? first_springs(in) : later_springs(in, pose, step, settings.later_band, track);
    const Eigen::Vector3d centre = in.centre + pose.translation;
    const Eigen::Vector3d pivot = pivot_for(grip, centre, springs, in.progress);
    const BedMode mode =
        grip_about(grip, pivot, centre, weight, settings.friction, slip, in.progress, springs);
    const PassOutcome o = minimise(springs, weight, pose, mode, settings, in.progress);
    ++out.passes;
    out.iterations += o.iterations;
    out.springs = springs.size();
    out.held = o.held;
    out.ran_away = o.ran_away;
    report(springs, weight, o.xi, mode, in.progress, out, out.force_residual, out.torque_residual);
    if (grip != Grip::kNone)
      friction = friction_needed(springs, o.xi, pivot, settings.friction, in.progress);
    step = about_centre(o.xi, pivot, centre);
    // Move the body by the motion found: x' = c' + t + R(theta) (x - c').
    pose.translation += step.head<3>();
    pose.rotation = rotation_of(step.tail<3>()) * pose.rotation;
    release_checked(springs, in.progress);
    const bool still = step.head<3>().norm() < kStill && step.tail<3>().norm() < kStill;
    if (!o.held || still) break;
  }
  out.held = out.held && !out.ran_away && friction_holds(grip, friction);
  out.friction_share = grip == Grip::kNone ? 0.0 : friction.share;
  out.slid = grip == Grip::kSlip;
  // A later pass lists the vertices it measured far from their cell last.
  // Each vertex has one spring at most, so the order is the same whichever
  // sort makes it; mostly it already holds, and a check costs less.
  const auto by_vertex = [](const BedContact& a, const BedContact& b) {
    return a.vertex < b.vertex;
  };
  in.progress.check();
  if (!std::is_sorted(out.contacts.begin(), out.contacts.end(), by_vertex))
    std::sort(out.contacts.begin(), out.contacts.end(), by_vertex);
  out.translation = pose.translation;
  out.rotation = angle_of(pose.rotation);
  out.sink = 0.0 - pose.translation.z();  // +0 when nothing moved
  if (settings.measure_final_residual) {
    std::vector<Spring> springs = later_springs(in, pose, step, settings.later_band, track);
    const Eigen::Vector3d centre = in.centre + pose.translation;
    const BedMode mode = grip_about(grip, pivot_for(grip, centre, springs, in.progress), centre,
                                    weight, settings.friction, slip, in.progress, springs);
    ElasticBedResult scratch;
    report(springs, weight, Vector6d::Zero(), mode, in.progress, scratch, out.final_force_residual,
           out.final_torque_residual);
    release_checked(springs, in.progress);
    release_checked(scratch.contacts, in.progress);
  }
  release_checked(track.signed_low, in.progress);
  release_checked(track.clear, in.progress);
  release_checked(track.lever, in.progress);
  return out;
}

}  // namespace

// The body sticks where it sits while friction can hold it there (or tips
// over there: not held); where the springs push it harder than friction
// holds, it slides against friction at its limit until they push no harder;
// where that finds no balance (or with no friction), it slides as the
// frictionless bed lets it (docs/metrics.md, "Friction").
ElasticBedResult settle_on_elastic_bed(const std::vector<Eigen::Vector3d>& positions,
                                       const std::vector<double>& stiffness,
                                       const std::vector<double>& area,
                                       const Eigen::Vector3d& centre_of_mass, double weight,
                                       const SeatSurface& surface, const BodyProximity& proximity,
                                       const ElasticBedSettings& settings,
                                       const Progress& progress) {
  ElasticBedResult out;
  if (surface.empty() || positions.empty() || !(weight > 0)) return out;
  if (proximity.size() != positions.size() || proximity.radius() < settings.band ||
      proximity.radius() < settings.later_band)
    fail(SEAT_ERR_INTERNAL,
         "elastic bed: proximity of %zu vertices within %g m for %zu within %g m", proximity.size(),
         proximity.radius(), positions.size(), settings.band);
  const BedInput in{positions, stiffness, area,     centre_of_mass,
                    surface,   proximity, settings, progress};
  Friction friction;
  if (settings.friction > 0) {
    out = settle_passes(in, weight, Grip::kStick, Eigen::Vector3d::Zero(), friction);
    // A body that tips over while friction holds it is not held, and no
    // slide would hold it: that is the answer.
    if (out.held || out.ran_away) return out;
    if (friction.force > 1.0 && friction.direction.squaredNorm() > 0) {
      Friction sliding;
      out = settle_passes(in, weight, Grip::kSlip, friction.direction, sliding);
      if (out.held) return out;
    }
  }
  Friction none;
  out = settle_passes(in, weight, Grip::kNone, Eigen::Vector3d::Zero(), none);
  out.slid = settings.friction > 0;
  out.friction_share = friction.share;  // what sticking would have needed
  return out;
}

}  // namespace seat
