// Pushing faces out of the body and clearing the metrics' cuts (docs/template.md, "Repair": a
// deviation).
#include "fit/penetration_repair.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/numeric.h"
#include "geometry/body_proximity.h"
#include "geometry/seat_surface_query.h"
#include "geometry/vertex_buckets.h"
#include "grid/grid_surface.h"

namespace seat {
namespace {

constexpr int kPasses = 12;
// Vertices further behind a face than this belong to another part of the
// body, seen through the face's infinite extension (m); they fade out over
// the last kDepthFade (docs/stability.md).
constexpr double kDepthLimit = 0.12;
constexpr double kDepthFade = 0.02;
// The cells of the body's vertex buckets: about a face's reach (m), bigger
// for a body over 6.4 m across.
constexpr double kBucketCell = 0.1;
constexpr double kMaxBucketsPerAxis = 64;
// Faces are pushed this far clear of the softness, so rounding and the
// optimisation's small moves do not leave a cut (m); a vertex this close to
// cutting already counts, with a push that starts from nothing there
// (docs/stability.md).
constexpr double kClearance = 0.004;
constexpr double kNearCut = 0.001;
constexpr double kClearanceRamp = 0.002;
// The passes stop once no face needs more than this (m): a step this small
// is the only jump the stopping rule can make.
constexpr double kPushDone = 1e-9;
// No vertex moves further than this in all (m): a face that cannot get clear
// within it is reported by the metrics instead of wandering off the body.
constexpr double kMaxDisplacement = 0.06;
// How far past its corners a face looks for body vertices behind it, and
// over how much more their weight falls to 0 (m).
constexpr double kCreaseMargin = 0.03;
constexpr double kCreaseFade = 0.01;
// A corner turning less than this (the sine of about 3 degrees) is pulled in,
// so faces end clearly convex, not on the edge of it.
constexpr double kConvexMargin = 0.05;
constexpr int kConvexPasses = 12;
constexpr double kBulge = 0.15;
constexpr int kConvexBisections = 30;
// clear_cuts: passes, how far from the seat a cut vertex is looked for (the
// metrics' band), and how far past the softness a cleared vertex ends (m).
constexpr int kCutPasses = 10;
constexpr double kCutSearchRadius = 0.1;
constexpr double kCutClearance = 0.002;
constexpr double kCutClearanceRamp = 0.001;
constexpr double kPushFloor = 1e-10;
// A cut is shared by every face within this of its closest one, fully by the
// closest and less and less by the others (m).
constexpr double kCutShare = 0.005;

// 0 -> 1 over [0, 1] with zero slope at both ends.
double smooth01(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

// How far a face moves for a vertex `cut` beyond its softness, continuous
// in the cut (docs/stability.md): a real cut is cleared by kNearCut at once
// and by up to kClearance as it deepens to kClearanceRamp, so rounding and
// the optimisation's small moves do not leave it; a vertex up to kNearCut
// short of cutting gets a push growing from nothing, n ((cut + n) / n)^2,
// that meets the cut's at 0. The slope is at most 1 + (c - n) / ramp.
double cleared(double cut) {
  if (cut >= 0)
    return cut + kNearCut + (kClearance - kNearCut) * std::min(cut / kClearanceRamp, 1.0);
  if (!(cut > -kNearCut)) return 0;
  const double x = (cut + kNearCut) / kNearCut;
  return kNearCut * x * x;
}

// The same for the last repair's cuts, which are only ever real ones: an
// overshoot growing to `clearance` as the cut grows to `ramp`, 0 for none.
// Even the smallest cut is pushed kPushFloor clear: a move below the
// coordinates' resolution would be lost to rounding, and the cut with it.
double cleared_cut(double cut, double clearance, double ramp) {
  if (!(cut > 0)) return 0;
  return cut + std::max(clearance * std::min(cut / ramp, 1.0), kPushFloor);
}

struct FaceFrame {
  Eigen::Vector3d centre, normal, axis_u, axis_v;
  std::array<Eigen::Vector2d, 4> corners;
};

FaceFrame face_frame(const SeatGrid& g, uint32_t r, uint32_t c) {
  const std::array<uint32_t, 4> q = g.quad(r, c);
  FaceFrame f;
  f.centre = Eigen::Vector3d::Zero();
  for (uint32_t i : q) f.centre += g.vertices[i] / 4.0;
  f.normal = (g.vertices[q[2]] - g.vertices[q[0]]).cross(g.vertices[q[3]] - g.vertices[q[1]]);
  f.normal = f.normal.norm() > kNoDirection ? Eigen::Vector3d(f.normal.normalized())
                                            : Eigen::Vector3d::UnitZ();
  f.axis_u = f.normal.unitOrthogonal();
  f.axis_v = f.normal.cross(f.axis_u);
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d d = g.vertices[q[i]] - f.centre;
    Eigen::Vector2d p(d.dot(f.axis_u), d.dot(f.axis_v));
    // Grown a little, so a vertex in the crease between two faces that meet
    // at an angle (the heel between the feet and the calves) is seen by both.
    if (p.norm() > kNoDirection) p += p.normalized() * kCreaseMargin;
    f.corners[i] = p;
  }
  return f;
}

// 1 inside the projected quad (either winding), falling to 0 kCreaseFade
// outside its edges: a vertex that crosses them fades in rather than
// jumping in (docs/stability.md).
double quad_weight(const std::array<Eigen::Vector2d, 4>& q, const Eigen::Vector2d& p) {
  double area = 0;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d& a = q[i];
    const Eigen::Vector2d& b = q[(i + 1) % 4];
    area += a.x() * b.y() - a.y() * b.x();
  }
  const double orientation = area < 0 ? -1.0 : 1.0;
  double outside = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d e = q[(i + 1) % 4] - q[i];
    const double length = e.norm();
    if (!(length > kNoDirection)) continue;
    const Eigen::Vector2d out = orientation * Eigen::Vector2d(e.y(), -e.x()) / length;
    outside = std::max(outside, (p - q[i]).dot(out));
  }
  return 1.0 - smooth01(outside / kCreaseFade);
}

// How far the face must move back for no body vertex to lie deeper than its
// softness, each vertex weighed by how far inside the face and how shallow it is.
double needed_push(const PosedBody& body, const VertexBuckets& buckets,
                   const std::vector<double>& softness, const FaceFrame& f, double radius) {
  double push = 0;
  buckets.for_each_near(f.centre, radius, [&](uint32_t v) {
    const Eigen::Vector3d d = body.positions[v] - f.centre;
    if (d.squaredNorm() > radius * radius) return;
    const double depth = -d.dot(f.normal);
    const double cut = depth - softness[v];
    if (!(cut > -kNearCut) || depth >= kDepthLimit) return;
    const double w = (1.0 - smooth01((depth - (kDepthLimit - kDepthFade)) / kDepthFade)) *
                     quad_weight(f.corners, Eigen::Vector2d(d.dot(f.axis_u), d.dot(f.axis_v)));
    push = std::max(push, w * cleared(cut));
  });
  return push;
}

// Each corner of a face moves at least `push` back along the face's normal;
// a corner shared by faces takes the largest push in each direction.
void push_corners_back(const SeatGrid& g, uint32_t r, uint32_t c, const Eigen::Vector3d& normal,
                       double push, std::vector<Eigen::Vector3d>& move) {
  for (uint32_t i : g.quad(r, c)) {
    const double along = -move[i].dot(normal);
    if (along < push) move[i] -= normal * (push - along);
  }
}

// The moves added to where the vertices stood before the passes, capped at
// kMaxDisplacement in all. Pinned vertices stay; with the floor rectangle
// pinned, the seat stands on the floor, so nothing goes below it.
void apply_moves(SeatGrid& g, const std::vector<Eigen::Vector3d>& original,
                 const std::vector<Eigen::Vector3d>& move, const std::vector<uint8_t>* pinned) {
  for (size_t i = 0; i < g.vertices.size(); ++i) {
    if (pinned != nullptr && (*pinned)[i]) continue;
    Eigen::Vector3d total = g.vertices[i] + move[i] - original[i];
    if (total.norm() > kMaxDisplacement) total *= kMaxDisplacement / total.norm();
    g.vertices[i] = original[i] + total;
    if (pinned != nullptr) g.vertices[i].z() = std::max(g.vertices[i].z(), g.floor_z);
  }
}

// The turns at a face's corners along its diagonals' normal, as the metrics
// judge convexity (docs/metrics.md); false for a face of no area.
bool corner_turns(const SeatGrid& g, const std::array<uint32_t, 4>& q, double turns[4]) {
  const auto& v = g.vertices;
  const Eigen::Vector3d n = (v[q[2]] - v[q[0]]).cross(v[q[3]] - v[q[1]]);
  const double scale = (v[q[2]] - v[q[0]]).norm() * (v[q[3]] - v[q[1]]).norm();
  if (!(n.norm() > kDegenerateArea * scale)) return false;
  const Eigen::Vector3d unit = n.normalized();
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d e0 = v[q[i]] - v[q[(i + 3) % 4]];
    const Eigen::Vector3d e1 = v[q[(i + 1) % 4]] - v[q[i]];
    turns[i] = e0.cross(e1).dot(unit) / std::max(1e-300, e0.norm() * e1.norm());
  }
  return true;
}

// Corner i's target: just past the line through its neighbours, away from
// the opposite corner (a reflex corner comes out, a straight one bulges).
Eigen::Vector3d convex_target(const SeatGrid& g, const std::array<uint32_t, 4>& q, int i) {
  const Eigen::Vector3d mid = 0.5 * (g.vertices[q[(i + 1) % 4]] + g.vertices[q[(i + 3) % 4]]);
  return mid + kBulge * (mid - g.vertices[q[(i + 2) % 4]]);
}

// Moves corner i towards its target just as far as brings the turn at
// corner `watch` (i itself, or a pinned corner i must make up for) to the
// margin, at most half-way: a projection onto the convex faces, so a face
// already convex stays as it is and a corner on the margin moves by nothing
// (docs/stability.md).
void project_corner(SeatGrid& g, const std::array<uint32_t, 4>& q, int i, int watch,
                    const std::vector<uint8_t>* pinned) {
  const uint32_t corner = q[i];
  const Eigen::Vector3d from = g.vertices[corner], to = convex_target(g, q, i);
  auto turn_at = [&](double t) {
    g.vertices[corner] = from + t * (to - from);
    double turns[4];
    return corner_turns(g, q, turns) ? turns[watch] : -1.0;
  };
  double lo = 0, hi = 0.5;
  if (turn_at(hi) < kConvexMargin) {
    lo = hi;
  } else {
    for (int k = 0; k < kConvexBisections; ++k) {
      const double mid = 0.5 * (lo + hi);
      (turn_at(mid) < kConvexMargin ? lo : hi) = mid;
    }
  }
  g.vertices[corner] = from + hi * (to - from);
  // With the floor rectangle pinned, the seat stands on the floor.
  if (pinned != nullptr) g.vertices[corner].z() = std::max(g.vertices[corner].z(), g.floor_z);
}

// One pass over a face: each movable corner short of the margin projected;
// a face of no area has its first movable corner moved half-way.
bool convex_pass(SeatGrid& g, const std::array<uint32_t, 4>& q,
                 const std::vector<uint8_t>* pinned) {
  auto movable = [&](int i) { return pinned == nullptr || !(*pinned)[q[i]]; };
  double turns[4];
  if (!corner_turns(g, q, turns)) {
    for (int i = 0; i < 4; ++i) {
      if (!movable(i)) continue;
      g.vertices[q[i]] += 0.5 * (convex_target(g, q, i) - g.vertices[q[i]]);
      if (pinned != nullptr) g.vertices[q[i]].z() = std::max(g.vertices[q[i]].z(), g.floor_z);
      return true;
    }
    return true;
  }
  bool moved = false;
  for (int i = 0; i < 4; ++i) {
    if (!(turns[i] < kConvexMargin)) continue;
    // A pinned corner is made up for by the movable corner that turns least.
    int j = -1;
    if (movable(i)) {
      j = i;
    } else {
      for (int k = 0; k < 4; ++k)
        if (movable(k) && (j < 0 || turns[k] < turns[j])) j = k;
    }
    if (j < 0) continue;
    project_corner(g, q, j, i, pinned);
    moved = true;
    if (!corner_turns(g, q, turns)) break;
  }
  return moved;
}

}  // namespace

int make_faces_convex(SeatGrid& g, const std::vector<uint8_t>* pinned) {
  int left = 0;
  for (int pass = 0; pass < kConvexPasses; ++pass) {
    left = 0;
    for (uint32_t r = 0; r < g.rows; ++r)
      for (uint32_t c = 0; c < g.cols; ++c) left += convex_pass(g, g.quad(r, c), pinned) ? 1 : 0;
    if (left == 0) return 0;
  }
  return left;
}

double push_faces_out_of_body(const PosedBody& body, const std::vector<double>& softness,
                              SeatGrid& g, const Progress& progress,
                              const std::vector<uint8_t>* pinned) {
  double left = 0;
  const std::vector<Eigen::Vector3d> original = g.vertices;
  const VertexBuckets buckets(body.positions, kBucketCell, kMaxBucketsPerAxis, progress);
  // A fixed number of passes, each a continuous function of the last one's
  // grid; they end early only where nothing is left to push, where the
  // passes to come would change nothing.
  for (int pass = 0; pass < kPasses; ++pass) {
    std::vector<Eigen::Vector3d> move(g.vertices.size(), Eigen::Vector3d::Zero());
    double most = 0;
    left = 0;
    for (uint32_t r = 0; r < g.rows; ++r) {
      for (uint32_t c = 0; c < g.cols; ++c) {
        progress.check();
        const FaceFrame f = face_frame(g, r, c);
        double radius = 0;
        for (const Eigen::Vector2d& p : f.corners) radius = std::max(radius, p.norm());
        radius = std::hypot(radius + kCreaseFade, kDepthLimit);
        const double push = needed_push(body, buckets, softness, f, radius);
        if (!(push > 0)) continue;
        most = std::max(most, push);
        left = std::max(left, push - kClearance);
        push_corners_back(g, r, c, f.normal, push, move);
      }
    }
    if (!(most > kPushDone)) return left;
    apply_moves(g, original, move, pinned);
  }
  return left;
}

namespace {

// The metrics' question (docs/metrics.md) through the metrics' own code.
FaceCuts cuts_of(const PosedBody& body, const std::vector<double>& softness, const SeatGrid& g,
                 const Progress& progress) {
  const SeatSurface surface(grid_surface(g));
  const BodyProximity proximity(surface, body.positions, kCutSearchRadius, 0.0, progress);
  return cuts_by_face(proximity, softness, g.faces.size());
}

// Each face's push for the cuts. A cut is shared by every face within
// kCutShare of the vertex's closest one, wholly by that and less by the
// farther, so a vertex in the crease between two faces does not send its
// push to one or the other by a hair (docs/stability.md).
std::vector<double> shared_pushes(const PosedBody& body, const SeatGrid& g, const FaceCuts& cuts,
                                  const Progress& progress) {
  const size_t faces = g.faces.size();
  std::vector<double> push(faces, 0.0), distance(faces);
  const SeatSurface surface(grid_surface(g));
  for (size_t k = 0; k < cuts.vertices.size(); ++k) {
    progress.check();
    const Eigen::Vector3d& x = body.positions[cuts.vertices[k]];
    double nearest = std::numeric_limits<double>::infinity();
    for (size_t f = 0; f < faces; ++f) {
      const double a = surface.closest_on(x, static_cast<uint32_t>(2 * f)).squared_distance;
      const double b = surface.closest_on(x, static_cast<uint32_t>(2 * f + 1)).squared_distance;
      distance[f] = std::sqrt(std::min(a, b));
      nearest = std::min(nearest, distance[f]);
    }
    const double amount = cleared_cut(cuts.beyond[k], kCutClearance, kCutClearanceRamp);
    for (size_t f = 0; f < faces; ++f) {
      const double share = 1.0 - smooth01((distance[f] - nearest) / kCutShare);
      push[f] = std::max(push[f], share * amount);
    }
  }
  return push;
}

}  // namespace

// A fixed number of passes, each a continuous function of the grid before
// it: no best-of, no stall rule (docs/stability.md). They end early only
// where no cut is left, where the passes to come would change nothing.
bool clear_cuts(const PosedBody& body, const std::vector<double>& softness, SeatGrid& g,
                const std::vector<uint8_t>* pinned, const Progress& progress,
                const FaceCuts* first) {
  const std::vector<Eigen::Vector3d> original = g.vertices;
  for (int pass = 0; pass < kCutPasses; ++pass) {
    const FaceCuts cuts =
        pass == 0 && first != nullptr ? *first : cuts_of(body, softness, g, progress);
    if (!(cuts.deepest > 0)) break;
    // No vertex moves more than kMaxDisplacement from where it began, so a
    // cut deeper than that stays (an armrest through the thigh, a seat
    // through a twisted back): the passes would only spend time on it.
    if (cuts.deepest > kMaxDisplacement) break;
    const std::vector<double> push = shared_pushes(body, g, cuts, progress);
    std::vector<Eigen::Vector3d> move(g.vertices.size(), Eigen::Vector3d::Zero());
    for (uint32_t r = 0; r < g.rows; ++r) {
      for (uint32_t c = 0; c < g.cols; ++c) {
        const double p = push[r * g.cols + c];
        if (p > 0) push_corners_back(g, r, c, face_frame(g, r, c).normal, p, move);
      }
    }
    apply_moves(g, original, move, pinned);
    make_faces_convex(g, pinned);
  }
  return g.vertices != original;
}

}  // namespace seat
