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
// body, seen through the face's infinite extension (m).
constexpr double kDepthLimit = 0.12;
// The cells of the body's vertex buckets: about a face's reach (m), bigger
// for a body over 6.4 m across.
constexpr double kBucketCell = 0.1;
constexpr double kMaxBucketsPerAxis = 64;
// Pushes overshoot by this much so rounding does not leave a cut (m).
constexpr double kClearance = 0.004;
// No vertex moves further than this in all (m): a face that cannot get clear
// within it is reported by the metrics instead of wandering off the body.
constexpr double kMaxDisplacement = 0.06;
// How far past its corners a face looks for body vertices behind it (m).
constexpr double kCreaseMargin = 0.03;
// A corner turning less than this (the sine of about 3 degrees) is pulled in,
// so faces end clearly convex, not on the edge of it.
constexpr double kConvexMargin = 0.05;
constexpr int kConvexPasses = 12;
constexpr double kBulge = 0.15;
// clear_cuts: passes, how far from the seat a cut vertex is looked for (the
// metrics' band), and how far past the softness a cleared vertex ends (m).
constexpr int kCutPasses = 10;
constexpr int kCutStall = 2;  // passes without a shallower cut before giving up
constexpr double kCutSearchRadius = 0.1;
constexpr double kCutClearance = 0.002;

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

// Inside the projected quad (either winding).
bool inside(const std::array<Eigen::Vector2d, 4>& q, const Eigen::Vector2d& p) {
  int sign = 0;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d e = q[(i + 1) % 4] - q[i], d = p - q[i];
    const double cross = e.x() * d.y() - e.y() * d.x();
    const int s = cross > 0 ? 1 : cross < 0 ? -1 : 0;
    if (s == 0) continue;
    if (sign == 0) sign = s;
    if (s != sign) return false;
  }
  return true;
}

// How far the face must move back for no body vertex to lie deeper than its softness.
double needed_push(const PosedBody& body, const VertexBuckets& buckets,
                   const std::vector<double>& softness, const FaceFrame& f, double radius) {
  double push = 0;
  buckets.for_each_near(f.centre, radius, [&](uint32_t v) {
    const Eigen::Vector3d d = body.positions[v] - f.centre;
    if (d.squaredNorm() > radius * radius) return;
    const double depth = -d.dot(f.normal);
    if (depth <= softness[v] || depth > kDepthLimit) return;
    if (!inside(f.corners, Eigen::Vector2d(d.dot(f.axis_u), d.dot(f.axis_v)))) return;
    push = std::max(push, depth - softness[v] + kClearance);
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

}  // namespace

namespace {

// The turn at each corner along the diagonals' normal, as the metrics judge
// convexity (docs/metrics.md): the corner with the smallest turn that may
// move, or -1 when every turn is clearly positive. A zero-area face gives its
// first movable corner.
int worst_corner(const SeatGrid& g, const std::array<uint32_t, 4>& q,
                 const std::vector<uint8_t>* pinned) {
  const auto& v = g.vertices;
  auto movable = [&](int i) { return pinned == nullptr || !(*pinned)[q[i]]; };
  const Eigen::Vector3d n = (v[q[2]] - v[q[0]]).cross(v[q[3]] - v[q[1]]);
  const double scale = (v[q[2]] - v[q[0]]).norm() * (v[q[3]] - v[q[1]]).norm();
  double turns[4];
  bool bad = false;
  if (!(n.norm() > kDegenerateArea * scale)) {
    for (int i = 0; i < 4; ++i) turns[i] = 0;
    bad = true;
  } else {
    const Eigen::Vector3d unit = n.normalized();
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector3d e0 = v[q[i]] - v[q[(i + 3) % 4]];
      const Eigen::Vector3d e1 = v[q[(i + 1) % 4]] - v[q[i]];
      turns[i] = e0.cross(e1).dot(unit) / std::max(1e-300, e0.norm() * e1.norm());
      bad |= turns[i] <= kConvexMargin;
    }
  }
  if (!bad) return -1;
  int worst = -1;
  for (int i = 0; i < 4; ++i) {
    if (movable(i) && (worst < 0 || turns[i] < turns[worst])) worst = i;
  }
  return worst;
}

}  // namespace

int make_faces_convex(SeatGrid& g, const std::vector<uint8_t>* pinned) {
  int left = 0;
  for (int pass = 0; pass < kConvexPasses; ++pass) {
    left = 0;
    for (uint32_t r = 0; r < g.rows; ++r) {
      for (uint32_t c = 0; c < g.cols; ++c) {
        const std::array<uint32_t, 4> q = g.quad(r, c);
        const int i = worst_corner(g, q, pinned);
        if (i < 0) continue;
        ++left;
        // Just past the line through its neighbours, away from the opposite
        // corner: a reflex corner comes out, a straight one bulges.
        const uint32_t corner = q[i];
        const Eigen::Vector3d mid = 0.5 * (g.vertices[q[(i + 1) % 4]] + g.vertices[q[(i + 3) % 4]]);
        const Eigen::Vector3d target = mid + kBulge * (mid - g.vertices[q[(i + 2) % 4]]);
        g.vertices[corner] += 0.5 * (target - g.vertices[corner]);
        // With the floor rectangle pinned, the seat stands on the floor.
        if (pinned != nullptr) g.vertices[corner].z() = std::max(g.vertices[corner].z(), g.floor_z);
      }
    }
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
  for (int pass = 0; pass < kPasses; ++pass) {
    std::vector<Eigen::Vector3d> move(g.vertices.size(), Eigen::Vector3d::Zero());
    left = 0;
    for (uint32_t r = 0; r < g.rows; ++r) {
      for (uint32_t c = 0; c < g.cols; ++c) {
        progress.check();
        const FaceFrame f = face_frame(g, r, c);
        double radius = 0;
        for (const Eigen::Vector2d& p : f.corners) radius = std::max(radius, p.norm());
        radius = std::hypot(radius, kDepthLimit);
        const double push = needed_push(body, buckets, softness, f, radius);
        if (push <= 0) continue;
        left = std::max(left, push - kClearance);
        push_corners_back(g, r, c, f.normal, push, move);
      }
    }
    if (left <= 0) return 0;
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

}  // namespace

bool clear_cuts(const PosedBody& body, const std::vector<double>& softness, SeatGrid& g,
                const std::vector<uint8_t>* pinned, const Progress& progress,
                const FaceCuts* first) {
  const std::vector<Eigen::Vector3d> original = g.vertices;
  std::vector<Eigen::Vector3d> best = g.vertices;
  double best_cut = std::numeric_limits<double>::infinity();
  int stalled = 0;
  for (int pass = 0; pass < kCutPasses; ++pass) {
    const FaceCuts cuts =
        pass == 0 && first != nullptr ? *first : cuts_of(body, softness, g, progress);
    const double cut = cuts.deepest;
    if (cut < best_cut) {
      best_cut = cut;
      best = g.vertices;
      stalled = 0;
    } else if (++stalled == kCutStall) {
      break;  // pushing further only moves the cut around
    }
    if (cut <= 0) break;
    // No vertex moves more than kMaxDisplacement from where it began, so a
    // cut deeper than that stays (an armrest through the thigh, a seat
    // through a twisted back): the passes would only spend time on it.
    if (cut > kMaxDisplacement) break;
    std::vector<Eigen::Vector3d> move(g.vertices.size(), Eigen::Vector3d::Zero());
    for (uint32_t r = 0; r < g.rows; ++r) {
      for (uint32_t c = 0; c < g.cols; ++c) {
        const double p = cuts.per_face[r * g.cols + c];
        if (p > 0) push_corners_back(g, r, c, face_frame(g, r, c).normal, p + kCutClearance, move);
      }
    }
    apply_moves(g, original, move, pinned);
    make_faces_convex(g, pinned);
  }
  g.vertices = best;
  return best != original;
}

}  // namespace seat
