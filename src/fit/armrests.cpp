// Armrests (thesis 4.3.4, Algorithm 6.7; minimal rectangle after Freeman and Shapira 1975).
#include "fit/armrests.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "body/body_stats.h"
#include "core/error.h"
#include "core/numeric.h"
#include "core/random.h"
#include "fit/body_directions.h"
#include "fit/fit_inputs.h"
#include "fit/plane_fitting.h"
#include "fit/segment_vertices.h"

namespace seat {
namespace {

constexpr double kFootprintMargin = 0.03;
// An armrest is a level rest: its plane within this of horizontal.
constexpr double kMaxTiltDeg = 30.0;
// The rectangle grows to at least this size so it is a rest, not a strip (m).
constexpr double kMinWidth = 0.06, kMinLength = 0.15;
// Other body parts this far under the armrest's top count as cut by it (m).
constexpr double kCutDepth = 0.10;
// The armrest's inner edge must clear the seat's edge by this much (m).
constexpr double kJoinGap = 0.01;
// An armrest is trimmed to clear the seat only when its width runs sideways
// at least this much (the cosine of about 70 degrees).
constexpr double kMinLateral = 0.35;
// The armrest plane's seed: fixed offsets keep the two sides independent of
// each other and of the seat's sampling.
constexpr uint64_t kSeedOffset[2] = {0x61726d6c, 0x61726d72};

constexpr uint32_t bit(int32_t role) { return 1u << role; }

using Point2 = Eigen::Vector2d;

double cross2(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Andrew's monotone chain.
std::vector<Point2> convex_hull(std::vector<Point2> p) {
  std::sort(p.begin(), p.end(), [](const Point2& a, const Point2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  std::vector<Point2> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross2(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross2(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

struct Rectangle {
  Point2 centre, axis;  // axis: unit, along the first side
  double half_a = 0, half_b = 0;
};

// The minimal-area rectangle has a side on a hull edge (Freeman and Shapira 1975).
Rectangle minimal_rectangle(const std::vector<Point2>& hull) {
  Rectangle best;
  double best_area = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < hull.size(); ++i) {
    Point2 e = hull[(i + 1) % hull.size()] - hull[i];
    if (e.norm() < kNoDirection) continue;
    e.normalize();
    const Point2 n(-e.y(), e.x());
    double a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
    for (const Point2& p : hull) {
      a0 = std::min(a0, p.dot(e));
      a1 = std::max(a1, p.dot(e));
      b0 = std::min(b0, p.dot(n));
      b1 = std::max(b1, p.dot(n));
    }
    const double area = (a1 - a0) * (b1 - b0);
    if (area < best_area) {
      best_area = area;
      best.axis = e;
      best.centre = e * (0.5 * (a0 + a1)) + n * (0.5 * (b0 + b1));
      best.half_a = 0.5 * (a1 - a0);
      best.half_b = 0.5 * (b1 - b0);
    }
  }
  return best;
}

const char* side_name(int side) { return side < 0 ? "left" : "right"; }

// Why an armrest was refused: the code hosts read (seat.h SEAT_ARMREST_*)
// and the words the CLI prints.
struct Refusal {
  uint32_t code = SEAT_ARMREST_NOT_TRIED;
  std::string words;
};

void refuse(Refusal& out, uint32_t code, int side, const std::string& what) {
  out.code = code;
  out.words = std::string("the ") + side_name(side) + " " + what;
}

// The forearm's supported vertices and the RANSAC plane through them
// (Algorithm 6.7, unconstrained: no parent).
struct ForearmPlane {
  SegmentPoints points;
  Eigen::Vector3d along;  // the forearm's direction on the floor plane
  PlaneFit fit;
};

bool fit_forearm_plane(const PosedBody& body, const FitInputs& in, const FitSettings& s, int side,
                       ForearmPlane& out, Refusal& reason) {
  const int32_t forearm = side < 0 ? SEAT_ROLE_FOREARM_L : SEAT_ROLE_FOREARM_R;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Selection sel = select_relevant(in.index, bit(forearm), up, in.total_importance);
  if (sel.weak) {
    refuse(reason, SEAT_ARMREST_NO_LOAD, side, "forearm carries no load");
    return false;
  }
  out.along = bone_direction(body, forearm);
  out.along.z() = 0;
  if (out.along.norm() < 1e-6) out.along = -Eigen::Vector3d::UnitX();
  out.along.normalize();
  out.points = make_segment_points(in.index, sel.ids, collision_vertices(in.index, bit(forearm)),
                                   out.along, up.cross(out.along), kFootprintMargin);
  FitControls c = in.controls;
  c.angle_penalty = 0;
  Random random(s.seed ^ kSeedOffset[side < 0 ? 0 : 1]);
  out.fit = fit_plane_ransac(out.points, PlaneContext{}, c, random);
  const double tilt = degrees(std::acos(std::min(1.0, out.fit.plane.normal.dot(up))));
  if (tilt > kMaxTiltDeg) {
    refuse(reason, SEAT_ARMREST_NOT_LEVEL, side, "forearm is not level");
    return false;
  }
  return true;
}

// The minimal rectangle of the supported forearm vertices on the plane, its
// long side along the forearm, grown to a rest's size; corners front-inner,
// back-inner, back-outer, front-outer.
bool armrest_rectangle(const ForearmPlane& arm, double supporting_distance, int side,
                       std::array<Eigen::Vector3d, 4>& corners, Refusal& reason) {
  const Plane& plane = arm.fit.plane;
  const Eigen::Vector3d u = (arm.along - plane.normal * arm.along.dot(plane.normal)).normalized();
  const Eigen::Vector3d v = plane.normal.cross(u);
  const SegmentPoints& pts = arm.points;
  std::vector<Point2> flat;
  for (size_t i = 0; i < pts.relevant.size(); ++i) {
    const double d = plane.signed_distance(pts.relevant[i]);
    if (d < -pts.relevant_softness[i] || d > supporting_distance) continue;
    const Eigen::Vector3d r = pts.relevant[i] - plane.centre;
    flat.emplace_back(r.dot(u), r.dot(v));
  }
  if (flat.size() < 3) {
    refuse(reason, SEAT_ARMREST_TOO_SMALL, side, "armrest plane supports too little");
    return false;
  }
  Rectangle rect = minimal_rectangle(convex_hull(flat));
  if (rect.half_a < rect.half_b) {
    rect.axis = Point2(-rect.axis.y(), rect.axis.x());
    std::swap(rect.half_a, rect.half_b);
  }
  rect.half_a = std::max(rect.half_a, 0.5 * kMinLength);
  rect.half_b = std::max(rect.half_b, 0.5 * kMinWidth);
  const Point2 across(-rect.axis.y(), rect.axis.x());
  std::array<Eigen::Vector3d, 4> corner;
  const double sa[4] = {-1, 1, 1, -1}, sb[4] = {-1, -1, 1, 1};
  for (int i = 0; i < 4; ++i) {
    const Point2 p =
        rect.centre + rect.axis * (sa[i] * rect.half_a) + across * (sb[i] * rect.half_b);
    corner[i] = plane.centre + u * p.x() + v * p.y();
  }
  // Front = smaller x; inner = nearer the body's middle (y towards 0).
  std::sort(corner.begin(), corner.end(),
            [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.x() < b.x(); });
  auto inner_first = [side](Eigen::Vector3d& a, Eigen::Vector3d& b) {
    if (side * a.y() > side * b.y()) std::swap(a, b);  // inner has the smaller |y| on its side
  };
  inner_first(corner[0], corner[1]);
  inner_first(corner[2], corner[3]);
  corners = {corner[0], corner[2], corner[3], corner[1]};
  return true;
}

// It must be joinable to the seat: its inner edge clears the seat's side.
// Where the forearm lies partly over the seat's edge (the narrower
// shoulders of the female shapes), the inner part is trimmed off while the
// rest stays at least kMinWidth wide; only then is it rejected.
bool trim_to_clear_seat(const SeatGrid& grid, int side, std::array<Eigen::Vector3d, 4>& corners,
                        Refusal& reason) {
  double seat_edge = side < 0 ? 1e300 : -1e300;
  const uint32_t j = side < 0 ? 0 : grid.cols;
  for (uint32_t k = 0; k <= grid.rows; ++k) {
    const double y = grid.vertex(k, j).y();
    seat_edge = side < 0 ? std::min(seat_edge, y) : std::max(seat_edge, y);
  }
  const double inner = side < 0 ? std::max(corners[0].y(), corners[1].y())
                                : std::min(corners[0].y(), corners[1].y());
  const double overlap = kJoinGap - side * (inner - seat_edge);
  if (overlap <= 0) return true;
  const Eigen::Vector3d outwards = corners[3] - corners[0];
  const double width = outwards.norm();
  const double lateral = width > 0 ? side * outwards.y() / width : 0.0;
  const double trim = lateral > kMinLateral ? overlap / lateral : width;
  if (width - trim < kMinWidth) {
    refuse(reason, SEAT_ARMREST_OVER_SEAT, side, "armrest lies over the seat");
    return false;
  }
  const Eigen::Vector3d shift = outwards * (trim / width);
  corners[0] += shift;
  corners[1] += shift;
  return true;
}

// Rejected when it cuts another part of the body (the thigh under a hand on
// the lap): a vertex of no arm role under the rectangle, less than
// kCutDepth below its top.
bool cuts_other_part(const PosedBody& body, const Plane& plane,
                     const std::array<Eigen::Vector3d, 4>& corners, double supporting_distance,
                     int side, const Progress& progress, Refusal& reason) {
  const uint32_t arm = bit(side < 0 ? SEAT_ROLE_FOREARM_L : SEAT_ROLE_FOREARM_R) |
                       bit(side < 0 ? SEAT_ROLE_UPPER_ARM_L : SEAT_ROLE_UPPER_ARM_R) |
                       bit(side < 0 ? SEAT_ROLE_HAND_L : SEAT_ROLE_HAND_R);
  const Eigen::Vector3d ra = corners[1] - corners[0], rb = corners[3] - corners[0];
  for (size_t i = 0; i < body.positions.size(); ++i) {
    progress.check_every(i);
    if (role_weight(body, i, arm) >= 0.5) continue;
    const Eigen::Vector3d d = body.positions[i] - corners[0];
    const double h = d.dot(plane.normal);
    if (h < -kCutDepth || h > supporting_distance) continue;
    const double ta = d.dot(ra) / ra.squaredNorm(), tb = d.dot(rb) / rb.squaredNorm();
    if (ta < 0 || ta > 1 || tb < 0 || tb > 1) continue;
    const char* role = seat_role_name(dominant_role(body, i));
    refuse(reason, SEAT_ARMREST_CUTS_BODY, side,
           std::string("armrest would cut the ") + (role != nullptr ? role : "body"));
    return true;
  }
  return false;
}

}  // namespace

// The phases of Algorithm 6.7: plane, rectangle, the trim that joins it to
// the seat, and the cut test.
ArmrestFit fit_armrest(const PosedBody& body, const std::vector<double>& importance,
                       const std::vector<double>& softness, const FitSettings& s,
                       const SeatGrid& grid, int side, const Progress& progress) {
  ArmrestFit out;
  const FitInputs in = make_fit_inputs(body, importance, softness, s, progress);
  ForearmPlane arm;
  Refusal why;
  bool fitted = fit_forearm_plane(body, in, s, side, arm, why);
  progress.check();  // between the plane search and the rectangle
  fitted = fitted && armrest_rectangle(arm, s.supporting_distance, side, out.corners, why) &&
           trim_to_clear_seat(grid, side, out.corners, why) &&
           !cuts_other_part(body, arm.fit.plane, out.corners, s.supporting_distance, side, progress,
                            why);
  progress.check();
  if (!fitted) {
    out.code = why.code;
    out.reason = why.words;
    return out;
  }
  out.plane.centre = arm.fit.plane.centre;
  out.plane.normal = arm.fit.plane.normal;
  out.plane.part = side < 0 ? SEAT_PART_ARMREST_LEFT : SEAT_PART_ARMREST_RIGHT;
  out.plane.method = arm.fit.method;
  out.plane.supported_weight = arm.fit.supported_weight / in.index.importance_scale;
  out.accepted = true;
  out.code = SEAT_ARMREST_ACCEPTED;
  return out;
}

const char* armrest_reason_name(int32_t reason) noexcept {
  static const char* const kNames[] = {"not_tried", "accepted",  "no_load",
                                       "not_level", "too_small", "over_seat",
                                       "cuts_body", "blocked",   "broke_seat"};
  if (reason < 0 || reason >= static_cast<int32_t>(sizeof kNames / sizeof kNames[0]))
    return "unknown";
  return kNames[reason];
}

SeatGrid add_armrest_columns(const SeatGrid& g, const ArmrestFit& a, int side) {
  SeatGrid out;
  out.rows = g.rows;
  out.cols = g.cols + 2;
  out.planes = g.planes;
  out.structure =
      g.structure | (side < 0 ? SEAT_STRUCTURE_ARMREST_LEFT : SEAT_STRUCTURE_ARMREST_RIGHT);
  out.fitted_rows = g.fitted_rows;
  out.floor_z = g.floor_z;
  const uint32_t shift = side < 0 ? 2 : 0;
  const uint32_t edge = side < 0 ? 0 : g.cols;  // the seat's vertex column on that side
  out.vertices.assign(static_cast<size_t>(out.rows + 1) * (out.cols + 1), Eigen::Vector3d::Zero());
  out.faces.assign(static_cast<size_t>(out.rows) * out.cols, GridFace{});
  for (uint32_t k = 0; k <= g.rows; ++k) {
    for (uint32_t j = 0; j <= g.cols; ++j)
      out.vertices[out.vertex_index(k, j + shift)] = g.vertex(k, j);
  }
  for (uint32_t r = 0; r < g.rows; ++r) {
    for (uint32_t c = 0; c < g.cols; ++c) out.faces[r * out.cols + c + shift] = g.face(r, c);
  }
  // The armrest takes the face row whose front edge lies nearest its front.
  uint32_t ka = 0;
  double nearest = 1e300;
  for (uint32_t k = 0; k < g.rows; ++k) {
    const double d = std::abs(g.vertex(k, edge).x() - a.corners[0].x());
    if (d < nearest) {
      nearest = d;
      ka = k;
    }
  }
  const uint32_t inner_col = side < 0 ? 1 : g.cols + 1, outer_col = side < 0 ? 0 : g.cols + 2;
  const Eigen::Vector3d out_dir(0, side, 0);
  const double gap = std::abs(a.corners[0].y() - g.vertex(ka, edge).y());
  const double width = (a.corners[3] - a.corners[0]).norm();
  for (uint32_t k = 0; k <= g.rows; ++k) {
    Eigen::Vector3d in, outer;
    if (k == ka) {
      in = a.corners[0];
      outer = a.corners[3];
    } else if (k == ka + 1) {
      in = a.corners[1];
      outer = a.corners[2];
    } else {
      // Elsewhere the two columns continue the seat's side outwards, level.
      in = g.vertex(k, edge) + out_dir * gap;
      outer = in + out_dir * width;
    }
    out.vertices[out.vertex_index(k, inner_col)] = in;
    out.vertices[out.vertex_index(k, outer_col)] = outer;
  }
  FittedPlane plane = a.plane;
  const int32_t plane_index = static_cast<int32_t>(out.planes.size());
  out.planes.push_back(plane);
  const uint32_t arm_face = side < 0 ? 0 : g.cols + 1, bridge_face = side < 0 ? 1 : g.cols;
  for (uint32_t r = 0; r < g.rows; ++r) {
    GridFace& bridge = out.faces[r * out.cols + bridge_face];
    bridge = GridFace{};
    GridFace& arm = out.faces[r * out.cols + arm_face];
    arm = GridFace{};
    if (r == ka) {
      arm.kind = SEAT_FACE_ARMREST;
      arm.part = plane.part;
      arm.plane = plane_index;
    }
  }
  return out;
}

}  // namespace seat
