// The advanced template model (thesis 4.3.1-4.3.3, Algorithms 6.2-6.6; docs/template.md).
#include "fit/advanced_template.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/numeric.h"
#include "core/random.h"
#include "fit/body_directions.h"
#include "fit/fit_inputs.h"
#include "fit/plane_fitting.h"
#include "fit/segment_vertices.h"

namespace seat {
namespace {

constexpr int kLegRows = 3;
constexpr int kFirstUpperRow = SEAT_ROW_SEAT;
constexpr uint32_t kMergedBit[kLegRows] = {SEAT_STRUCTURE_MERGED_FEET, SEAT_STRUCTURE_MERGED_SHINS,
                                           SEAT_STRUCTURE_MERGED_THIGHS};
// Collision vertices count over the relevant footprint plus this margin (m).
constexpr double kFootprintMargin = 0.03;
// The outer columns' least width, and how far past the part's edge they go (m).
constexpr double kMinOuterWidth = 0.04;
constexpr double kEdgeMargin = 0.02;
// The centre and outer columns share the vertices within this of the line
// between them (m; docs/stability.md).
constexpr double kColumnFade = 0.01;

// The column split of figure 4.7 with a soft edge: a vertex's share of the
// centre column falls from 1 to 0 across kColumnFade each side of the line
// at half_inner, and the outer column weighs it by the rest. On the
// manikin's regular mesh whole rows of vertices lie on that line to the
// last digit, and a hard split flipped them, and the planes, at random.
double centre_share(double sd, double half_inner) {
  const double x =
      std::clamp((half_inner + kColumnFade - std::abs(sd)) / (2 * kColumnFade), 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

void scale_weights(SegmentPoints& points, const std::vector<double>& share) {
  points.total_weight = 0;
  for (size_t i = 0; i < points.weight.size(); ++i) {
    points.weight[i] *= share[i];
    points.total_weight += points.weight[i];
  }
}

// Eq. 4.2: every vertex with any skinning weight on the segment's roles, so
// the blended skin around the joints (the knee, the hip) counts too. Whole
// neighbouring parts would not do: the infinite plane of the thighs passes
// above the shins hanging from the knee, and would be pushed to the floor.
uint32_t collision_roles(int row, int side) { return row_roles(row, side); }

struct ColumnLine {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();  // its ends
  Eigen::Vector3d up = Eigen::Vector3d::UnitX(), side = Eigen::Vector3d::UnitY();
};

struct Segment {
  bool fitted = false;
  PlaneFit fit;
};

class Builder {
 public:
  Builder(const PosedBody& body, const std::vector<double>& importance,
          const std::vector<double>& softness, const FitSettings& s, const Progress& progress)
      : body_(body), s_(s), random_(s.seed) {
    const FitInputs in = make_fit_inputs(body, importance, softness, s, progress);
    index_ = in.index;
    controls_ = in.controls;
    total_importance_ = in.total_importance;
  }

  SeatGrid build();

 private:
  // A leg rest's feet row runs on along the shins, under the heels.
  int direction_row(int row) const {
    return s_.variant.leg_rest && row == SEAT_ROW_FEET ? SEAT_ROW_SHINS : row;
  }
  Eigen::Vector3d row_direction(int row, int side) const {
    return seat::row_direction(body_, direction_row(row), side);
  }
  Eigen::Vector3d lateral(int row) const { return lateral_axis(body_, row); }
  Eigen::Vector3d support_normal(int row, int side) const {
    return seat::support_normal(body_, direction_row(row), side);
  }
  // The fallback ladder's rows on the skeleton's support plane (a leg rest's
  // shin and feet rows among them).
  bool skeleton(int row) const {
    const uint32_t leg_rest = (1u << SEAT_ROW_FEET) | (1u << SEAT_ROW_SHINS);
    const uint32_t rows = s_.variant.skeleton_rows | (s_.variant.leg_rest ? leg_rest : 0u);
    return (rows >> row) & 1u;
  }
  Selection select(uint32_t mask, const Eigen::Vector3d& support) const {
    return select_relevant(index_, mask, support, total_importance_);
  }
  PlaneFit fit_segment(const SegmentPoints& points, const PlaneContext& context, bool weak,
                       const Eigen::Vector3d& support);
  SegmentPoints points_for(const std::vector<uint32_t>& relevant, uint32_t collision_mask,
                           const Eigen::Vector3d& up, const Eigen::Vector3d& side,
                           int row = -1) const;

  void keep_collision_between_joints(SegmentPoints& pts, int row, int side) const;
  void fit_leg_rows();
  void fit_leg_row(int row, int side);
  void fit_merged_leg_row(int row);
  void merge_crossed_legs();
  void merge_all_leg_rows();
  void level_leg_rest();
  int kept_rows() const;
  void fit_upper_centres();
  void set_leg_lines(int row);
  void set_upper_lines(int row, const RowFrame& f);
  Eigen::Vector3d solve(int k, int j) const;
  void fit_upper_outer(int row, int side);
  SeatGrid assemble() const;
  void end_rows_at_joints(int row, int side, RowFrame& f) const;

  Eigen::Vector3d& vertex(int k, int j) { return vertices_[k * 4 + j]; }
  const Eigen::Vector3d& vertex(int k, int j) const { return vertices_[k * 4 + j]; }

  const PosedBody& body_;
  const FitSettings& s_;
  Random random_;
  BodyIndex index_;
  FitControls controls_;
  double total_importance_ = 0;
  int rows_ = SEAT_ROW_COUNT;
  uint32_t structure_ = 0;
  std::array<bool, kLegRows> merged_{};
  std::array<std::array<Segment, 3>, SEAT_ROW_COUNT> seg_{};
  std::array<RowFrame, SEAT_ROW_COUNT> upper_frame_{};
  std::array<std::array<RowFrame, 2>, kLegRows> leg_frame_{};  // left, right
  std::array<std::array<ColumnLine, 4>, SEAT_ROW_COUNT> lines_{};
  std::array<std::vector<uint32_t>, SEAT_ROW_COUNT> row_relevant_{};
  std::array<Eigen::Vector3d, (SEAT_ROW_COUNT + 1) * 4> vertices_{};
};

// The feet's ends are their own (toes and heel), so their footprint is not
// trimmed: the heel must not sink through the plate.
SegmentPoints Builder::points_for(const std::vector<uint32_t>& relevant, uint32_t collision_mask,
                                  const Eigen::Vector3d& up, const Eigen::Vector3d& side,
                                  int row) const {
  return make_segment_points(index_, relevant, collision_vertices(index_, collision_mask), up, side,
                             kFootprintMargin, row == SEAT_ROW_FEET ? 0.0 : kFootprintTrim);
}

namespace {

// The plane that bisects a joint's angle, as skinning splits a limb, its
// normal towards the side a row keeps.
struct JointPlane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
  bool keeps(const Eigen::Vector3d& x) const { return (x - point).dot(normal) >= 0; }
};

// A leg's bone for a row and the joint planes that end the row.
struct LegRowBounds {
  Eigen::Vector3d head = Eigen::Vector3d::Zero(), tail = Eigen::Vector3d::Zero();
  std::array<JointPlane, 2> ends;
  int count = 0;
  double distance2(const Eigen::Vector3d& x) const {
    const Eigen::Vector3d d = tail - head;
    const double t =
        d.squaredNorm() > 0 ? std::clamp((x - head).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    return (x - (head + t * d)).squaredNorm();
  }
  bool keeps(const Eigen::Vector3d& x) const {
    for (int k = 0; k < count; ++k) {
      if (!ends[k].keeps(x)) return false;
    }
    return true;
  }
};

// Between bones `proximal` and `distal`, at the distal bone's head; false
// when the skeleton lacks either or the limb is straight back on itself.
bool joint_plane(const PosedBody& body, int32_t proximal, int32_t distal, bool keep_distal,
                 JointPlane& out) {
  if (joint_of_role(body, proximal) < 0 || joint_of_role(body, distal) < 0) return false;
  const Eigen::Vector3d n = -bone_direction(body, proximal) - bone_direction(body, distal);
  if (n.norm() < kZeroLength) return false;
  out.point = joint_head(body, distal);
  out.normal = keep_distal ? Eigen::Vector3d(-n) : n;
  return true;
}

LegRowBounds leg_row_bounds(const PosedBody& body, int row, int leg) {
  const int32_t thigh = leg > 0 ? SEAT_ROLE_THIGH_R : SEAT_ROLE_THIGH_L;
  const int32_t shin = leg > 0 ? SEAT_ROLE_SHIN_R : SEAT_ROLE_SHIN_L;
  const int32_t foot = leg > 0 ? SEAT_ROLE_FOOT_R : SEAT_ROLE_FOOT_L;
  LegRowBounds b;
  const int32_t bone = row == SEAT_ROW_THIGHS ? thigh : shin;
  const int32_t next = row == SEAT_ROW_THIGHS ? shin : foot;
  if (joint_of_role(body, bone) < 0 || joint_of_role(body, next) < 0) return b;
  b.head = joint_head(body, bone);
  b.tail = joint_head(body, next);
  if (joint_plane(body, bone, next, false, b.ends[b.count])) ++b.count;
  if (row == SEAT_ROW_SHINS && joint_plane(body, thigh, shin, true, b.ends[b.count])) ++b.count;
  return b;
}

}  // namespace

// A leg row's face runs between its joints (end_rows_at_joints), so the skin
// past a joint is the next row's to clear: the thighs keep what lies on the
// thigh's side of the knee's bisecting plane, the shins what lies between the
// knee's and the ankle's. The calf under a bent knee lies behind the knee
// along the thigh, and only the bisector tells it from the thigh. Left in, it
// pushed the thigh's plane off the thigh (lean forward, 110 kg: the right
// thigh's face supported a quarter of its weight), and the back of the thigh
// pushed the shins' plane off the calves. Merged rows (crossed legs) judge
// each vertex by the leg it lies nearer.
void Builder::keep_collision_between_joints(SegmentPoints& pts, int row, int side) const {
  if (row != SEAT_ROW_THIGHS && row != SEAT_ROW_SHINS) return;
  const LegRowBounds left = leg_row_bounds(body_, row, -1);
  const LegRowBounds right = leg_row_bounds(body_, row, +1);
  size_t kept = 0;
  for (size_t i = 0; i < pts.collision.size(); ++i) {
    const Eigen::Vector3d& x = pts.collision[i];
    const LegRowBounds& leg = side < 0   ? left
                              : side > 0 ? right
                                         : (left.distance2(x) <= right.distance2(x) ? left : right);
    if (!leg.keeps(x)) continue;
    pts.collision[kept] = x;
    pts.collision_softness[kept] = pts.collision_softness[i];
    ++kept;
  }
  pts.collision.resize(kept);
  pts.collision_softness.resize(kept);
}

PlaneFit Builder::fit_segment(const SegmentPoints& points, const PlaneContext& context, bool weak,
                              const Eigen::Vector3d& support) {
  if (weak) return fit_plane_along(points, support, controls_);
  return fit_plane_ransac(points, context, controls_, random_);
}

// Algorithm 6.2: the reference from the importance-weighted mean normal, then
// RANSAC against it.
void Builder::fit_leg_row(int row, int side) {
  const uint32_t mask = row_roles(row, side);
  const Eigen::Vector3d support = support_normal(row, side);
  const Selection sel = select(mask, support);
  const std::vector<uint32_t>& ids = sel.ids;
  if (ids.empty()) {
    fail(SEAT_ERR_UNSUPPORTED_POSE, "the %s %s has no vertices to fit the %s row to",
         side < 0 ? "left" : "right",
         row == 0   ? "foot"
         : row == 1 ? "shin"
                    : "thigh",
         row == 0   ? "feet"
         : row == 1 ? "shins"
                    : "thighs");
  }
  const Eigen::Vector3d dir = row_direction(row, side);
  const Eigen::Vector3d lat = lateral(row);
  SegmentPoints pts = points_for(ids, collision_roles(row, side), dir, lat, row);
  keep_collision_between_joints(pts, row, side);
  PlaneFit fit = fit_segment(pts, PlaneContext{}, sel.weak || skeleton(row), support);
  Segment& seg = seg_[row][side < 0 ? 0 : 2];
  seg.fitted = true;
  seg.fit = fit;
  leg_frame_[row][side < 0 ? 0 : 1] = make_frame(fit.plane, dir, pts.relevant);
}

void Builder::fit_merged_leg_row(int row) {
  const uint32_t mask = row_roles(row, 0);
  const Eigen::Vector3d support = support_normal(row, 0);
  const Selection sel = select(mask, support);
  const std::vector<uint32_t>& ids = sel.ids;
  const Eigen::Vector3d dir = row_direction(row, 0);
  SegmentPoints pts = points_for(ids, collision_roles(row, 0), dir, lateral(row), row);
  keep_collision_between_joints(pts, row, 0);
  const PlaneFit fit = fit_segment(pts, PlaneContext{}, sel.weak || skeleton(row), support);
  for (int c = 0; c < 3; ++c) {
    seg_[row][c].fitted = true;
    seg_[row][c].fit = fit;
  }
  upper_frame_[row] = make_frame(fit.plane, dir, pts.relevant);
  merged_[row] = true;
}

void Builder::fit_leg_rows() {
  for (int row = 0; row < kLegRows; ++row) {
    fit_leg_row(row, -1);
    fit_leg_row(row, +1);
  }
}

// Algorithm 6.4: legs closer than the crossed-legs distance cannot be
// supported one by one; the row gets one plane. The distance is measured
// between the bones' midpoints across the body (the hips' axis), not between
// the fitted planes as in the thesis: a crossed thigh's loaded vertices sit
// near the hip, so its plane's centre says little about where the leg lies.
void Builder::merge_crossed_legs() {
  static constexpr int32_t kBone[kLegRows][2] = {{SEAT_ROLE_FOOT_L, SEAT_ROLE_FOOT_R},
                                                 {SEAT_ROLE_SHIN_L, SEAT_ROLE_SHIN_R},
                                                 {SEAT_ROLE_THIGH_L, SEAT_ROLE_THIGH_R}};
  const Eigen::Vector3d across = lateral(SEAT_ROW_THIGHS);
  for (int row = kLegRows - 1; row >= 0; --row) {
    const int32_t jl = joint_of_role(body_, kBone[row][0]);
    const int32_t jr = joint_of_role(body_, kBone[row][1]);
    if (jl < 0 || jr < 0) continue;
    const Eigen::Vector3d ml = 0.5 * (body_.joints[jl].head + body_.joints[jl].tail);
    const Eigen::Vector3d mr = 0.5 * (body_.joints[jr].head + body_.joints[jr].tail);
    if (std::abs((mr - ml).dot(across)) >= s_.crossed_legs_distance) continue;
    fit_merged_leg_row(row);
    structure_ |= kMergedBit[row];
  }
}

// The fallback ladder's merged legs: Algorithm 6.4's one plane per row for
// every leg row, whatever the distance between the legs.
void Builder::merge_all_leg_rows() {
  for (int row = 0; row < kLegRows; ++row) {
    if (merged_[row]) continue;
    fit_merged_leg_row(row);
    structure_ |= kMergedBit[row];
  }
}

// A leg rest (docs/template.md, "The fallback ladder"): the feet and shin
// rows of each leg (or of both, merged) share the lower of their two
// skeleton planes, which have the same normal, so one flat rest clears the
// calf and the heel; two parallel planes would leave a step at the ankle.
void Builder::level_leg_rest() {
  for (int c : {0, 1, 2}) {
    if (c == 1 && !merged_[SEAT_ROW_FEET]) continue;
    if (c != 1 && merged_[SEAT_ROW_FEET] != merged_[SEAT_ROW_SHINS]) return;
    Plane& feet = seg_[SEAT_ROW_FEET][c].fit.plane;
    Plane& shins = seg_[SEAT_ROW_SHINS][c].fit.plane;
    const Eigen::Vector3d n = shins.normal;
    const double lower = std::min(n.dot(feet.centre), n.dot(shins.centre));
    for (int row : {SEAT_ROW_FEET, SEAT_ROW_SHINS}) {
      Plane& plane = seg_[row][c].fit.plane;
      const Eigen::Vector3d shift = n * (lower - n.dot(plane.centre));
      plane.centre += shift;
      RowFrame& frame = merged_[row] ? upper_frame_[row] : leg_frame_[row][c == 0 ? 0 : 1];
      if (!merged_[row] || c == 1) frame.centre += shift;
    }
  }
}

// Algorithm 6.1's checkRequiredRows (thesis 4.3.3): back rows with too
// little importance end the chair; it becomes a stool. A row is judged
// together with the rows above it, which it would have to hold up: a lumbar
// row the rigid body barely touches stays when the shoulders lean back.
int Builder::kept_rows() const {
  if (!s_.special_cases) return SEAT_ROW_COUNT;
  if (!(total_importance_ > 0)) return SEAT_ROW_LOWER_BACK;
  std::array<double, SEAT_ROW_COUNT> share{};
  for (int row = SEAT_ROW_LOWER_BACK; row < SEAT_ROW_COUNT; ++row) {
    const Eigen::Vector3d support = support_normal(row, 0);
    for (uint32_t v : relevant_vertices(index_, row_roles(row, 0), support, kFacingCos)) {
      share[row] += weight_of(index_, v) / total_importance_;
    }
  }
  // Rows fall from the top while they and the rows above carry less than a
  // tenth of the threshold; then the back as a whole must reach it.
  int kept = SEAT_ROW_COUNT;
  double above = 0;
  for (int row = SEAT_ROW_COUNT - 1; row > SEAT_ROW_LOWER_BACK; --row) {
    above += share[row];
    if (above >= 0.1 * s_.back_row_share) break;
    kept = row;
  }
  double back = 0;
  for (int row = SEAT_ROW_LOWER_BACK; row < kept; ++row) back += share[row];
  if (back < s_.back_row_share) kept = SEAT_ROW_LOWER_BACK;
  return kept;
}

// Algorithm 6.3: each row from the seat up is approximated by PCA, which
// gives the references; the centre column's plane is RANSAC-fitted against
// them and its parent row.
void Builder::fit_upper_centres() {
  for (int row = kFirstUpperRow; row < rows_; ++row) {
    const uint32_t mask = row_roles(row, 0);
    const Eigen::Vector3d support = support_normal(row, 0);
    const Selection sel = select(mask, support);
    const std::vector<uint32_t>& ids = sel.ids;
    if (ids.empty()) {
      fail(SEAT_ERR_UNSUPPORTED_POSE, "the %s row has no body vertices to fit to",
           row == SEAT_ROW_SEAT ? "seat (pelvis)" : "back");
    }
    const Eigen::Vector3d dir = row_direction(row, 0);
    const Eigen::Vector3d lat = lateral(row);
    SegmentPoints all = points_for(ids, collision_roles(row, 0), dir, lat);
    const PlaneFit pca =
        sel.weak ? fit_plane_along(all, support, controls_) : fit_plane_pca(all, controls_);
    const RowFrame rough = make_frame(pca.plane, dir, all.relevant);
    // The centre column's share of the row (figure 4.7).
    const double half_inner = rough.width * s_.inner_width_fraction;
    std::vector<uint32_t> centre_ids;
    std::vector<double> share;
    for (uint32_t v : ids) {
      const double sd = (body_.positions[v] - rough.centre).dot(rough.side);
      if (std::abs(sd) >= half_inner + kColumnFade) continue;
      centre_ids.push_back(v);
      share.push_back(centre_share(sd, half_inner));
    }
    if (centre_ids.size() < 3) {
      centre_ids = ids;
      share.assign(ids.size(), 1.0);
    }
    SegmentPoints centre = points_for(centre_ids, collision_roles(row, 0), dir, lat);
    scale_weights(centre, share);
    centre.collision = all.collision;
    centre.collision_softness = all.collision_softness;
    centre.reference = all.reference;
    PlaneContext ctx;
    if (row > kFirstUpperRow) {
      ctx.has_parent = true;
      ctx.parent = seg_[row - 1][1].fit.plane;
      ctx.has_side = true;
      Eigen::Vector3d side = lat - dir * lat.dot(dir);
      ctx.side = side.norm() > kZeroLength ? Eigen::Vector3d(side.normalized()) : rough.side;
    }
    const PlaneFit fit = fit_segment(centre, ctx, sel.weak || skeleton(row), support);
    seg_[row][1].fitted = true;
    seg_[row][1].fit = fit;
    row_relevant_[row] = ids;
    // The row's frame on its final plane, over the whole row.
    upper_frame_[row] = make_frame(fit.plane, dir, all.relevant);
  }
}

// The legs' rows meet at the joints (ankle, knee, hip) rather than where their
// loaded vertices end: the thighs' load runs on under the buttocks, and the
// seat row would shrink to a sliver if the rows met there. The row lines'
// ends only guide vertices where the planes leave the boundary free.
void Builder::end_rows_at_joints(int row, int side, RowFrame& f) const {
  auto joint = [&](int32_t left, int32_t right) -> Eigen::Vector3d {
    if (side < 0) return joint_head(body_, left);
    if (side > 0) return joint_head(body_, right);
    return 0.5 * (joint_head(body_, left) + joint_head(body_, right));
  };
  auto along = [&](const Eigen::Vector3d& p) { return (p - f.centre).dot(f.up); };
  const Eigen::Vector3d ankle = joint(SEAT_ROLE_FOOT_L, SEAT_ROLE_FOOT_R);
  const Eigen::Vector3d knee = joint(SEAT_ROLE_SHIN_L, SEAT_ROLE_SHIN_R);
  const Eigen::Vector3d hip = joint(SEAT_ROLE_THIGH_L, SEAT_ROLE_THIGH_R);
  switch (row) {
    case SEAT_ROW_FEET:
      f.hi = along(ankle);
      break;
    case SEAT_ROW_SHINS:
      f.lo = along(ankle);
      f.hi = along(knee);
      break;
    case SEAT_ROW_THIGHS:
      f.lo = along(knee);
      f.hi = along(hip);
      break;
    case SEAT_ROW_SEAT:
      f.lo = std::min(along(hip), f.hi - 0.05);
      break;
    default:
      break;
  }
}

void Builder::set_upper_lines(int row, const RowFrame& f) {
  // The outer columns end at the border width beyond the inner ones, but not
  // past the part's own edge: a seat wider than the hips is sat beside by the
  // hands hanging there (docs/template.md).
  const double inner = f.width * s_.inner_width_fraction;
  const double edge = s_.variant.narrow_outer ? 0.5 * f.width : 0.5 * f.width + kEdgeMargin;
  const double outer = std::min(inner + s_.border_width, std::max(inner + kMinOuterWidth, edge));
  const std::array<double, 4> offsets = {-outer, -inner, inner, outer};
  for (int j = 0; j < 4; ++j) {
    ColumnLine& l = lines_[row][j];
    const Eigen::Vector3d base = f.centre + f.side * offsets[j];
    l.lo = base + f.up * f.lo;
    l.hi = base + f.up * f.hi;
    l.up = f.up;
    l.side = f.side;
  }
}

// Column lines of a leg row (thesis 4.3.2): each leg's inner side, and its
// outer side at least the border width beyond it.
void Builder::set_leg_lines(int row) {
  if (merged_[row]) {
    set_upper_lines(row, upper_frame_[row]);
    return;
  }
  for (int leg = 0; leg < 2; ++leg) {
    const RowFrame& f = leg_frame_[row][leg];
    const double towards_middle = leg == 0 ? 1.0 : -1.0;
    const double inner = towards_middle * 0.5 * f.width;
    const double own = s_.variant.narrow_outer ? f.width : std::max(f.width, s_.border_width);
    const double outer = inner - towards_middle * own;
    const int j_inner = leg == 0 ? 1 : 2, j_outer = leg == 0 ? 0 : 3;
    for (int pass = 0; pass < 2; ++pass) {
      ColumnLine& l = lines_[row][pass == 0 ? j_inner : j_outer];
      const Eigen::Vector3d base = f.centre + f.side * (pass == 0 ? inner : outer);
      l.lo = base + f.up * f.lo;
      l.hi = base + f.up * f.hi;
      l.up = f.up;
      l.side = f.side;
    }
  }
}

// Vertex (k, j): on the planes of its fitted faces, on the column lines of
// the rows it joins, and at the end of the first and last rows.
Eigen::Vector3d Builder::solve(int k, int j) const {
  std::vector<PointConstraint> cs;
  Eigen::Vector3d guess = Eigen::Vector3d::Zero();
  int guesses = 0;
  for (int r : {k - 1, k}) {
    if (r < 0 || r >= rows_) continue;
    const ColumnLine& l = lines_[r][j];
    const Eigen::Vector3d& p = r == k - 1 ? l.hi : l.lo;
    cs.push_back({l.side, p, 1.0});
    guess += p;
    ++guesses;
    for (int c : {j - 1, j}) {
      if (c < 0 || c > 2 || !seg_[r][c].fitted) continue;
      cs.push_back({seg_[r][c].fit.plane.normal, seg_[r][c].fit.plane.centre, 1.0});
    }
  }
  if (k == 0) cs.push_back({lines_[0][j].up, lines_[0][j].lo, 1.0});
  if (k == rows_) cs.push_back({lines_[rows_ - 1][j].up, lines_[rows_ - 1][j].hi, 1.0});
  return solve_vertex(cs, guess / std::max(guesses, 1));
}

// Algorithm 6.5: an outer segment turns about its two locked inner vertices
// (fixed RANSAC).
void Builder::fit_upper_outer(int row, int side) {
  const int col = side < 0 ? 0 : 2, j_inner = side < 0 ? 1 : 2, j_outer = side < 0 ? 0 : 3;
  const RowFrame& f = upper_frame_[row];
  const double half_inner = f.width * s_.inner_width_fraction;
  std::vector<uint32_t> ids;
  std::vector<double> share;
  for (uint32_t v : row_relevant_[row]) {
    const double sd = (body_.positions[v] - f.centre).dot(f.side);
    if (side * sd <= half_inner - kColumnFade) continue;
    ids.push_back(v);
    share.push_back(1.0 - centre_share(sd, half_inner));
  }
  Segment& seg = seg_[row][col];
  seg.fitted = true;
  if (ids.size() < 3 || skeleton(row)) {
    seg.fit = seg_[row][1].fit;  // nothing to the side: continue the centre
    seg.fit.method = SEAT_FIT_FIXED_RANSAC;
    seg.fit.supported_weight = 0;
    return;
  }
  const Eigen::Vector3d dir = row_direction(row, 0);
  SegmentPoints pts = points_for(ids, collision_roles(row, 0), dir, f.side);
  scale_weights(pts, share);
  pts.reference = seg_[row][1].fit.plane.normal;
  PlaneContext ctx;
  const Segment& previous = seg_[row - 1][col];
  ctx.has_parent = previous.fitted;
  if (previous.fitted) ctx.parent = previous.fit.plane;
  ctx.has_side = true;
  ctx.side = f.side;
  DegenerationGuard guard;
  if (previous.fitted) {
    guard.active = true;
    guard.v0 = vertex(row - 1, j_inner);
    Eigen::Vector3d d0 = vertex(row - 1, j_outer) - vertex(row - 1, j_inner);
    guard.d0 =
        d0.norm() > kZeroLength ? Eigen::Vector3d(d0.normalized()) : Eigen::Vector3d(side * f.side);
    guard.previous = previous.fit.plane;
    guard.previous_normal = previous.fit.plane.normal;
    guard.width = s_.border_width;
  }
  seg.fit =
      fit_plane_fixed(pts, vertex(row, j_inner), vertex(row + 1, j_inner), ctx, guard, controls_);
  if (!seg.fit.found) {
    seg.fit = seg_[row][1].fit;
    seg.fit.method = SEAT_FIT_FIXED_RANSAC;
  }
}

SeatGrid Builder::build() {
  fit_leg_rows();
  if (s_.special_cases) merge_crossed_legs();
  if (s_.variant.merge_legs) merge_all_leg_rows();
  if (s_.variant.leg_rest) level_leg_rest();
  rows_ = kept_rows();
  if (rows_ == SEAT_ROW_LOWER_BACK) structure_ |= SEAT_STRUCTURE_STOOL;
  fit_upper_centres();
  for (int row = 0; row < kLegRows; ++row) {
    end_rows_at_joints(row, -1, leg_frame_[row][0]);
    end_rows_at_joints(row, +1, leg_frame_[row][1]);
    if (merged_[row]) end_rows_at_joints(row, 0, upper_frame_[row]);
  }
  end_rows_at_joints(SEAT_ROW_SEAT, 0, upper_frame_[SEAT_ROW_SEAT]);
  for (int row = 0; row < kLegRows; ++row) set_leg_lines(row);
  for (int row = kFirstUpperRow; row < rows_; ++row) set_upper_lines(row, upper_frame_[row]);
  for (int k = 0; k < kFirstUpperRow; ++k) {
    for (int j = 0; j < 4; ++j) vertex(k, j) = solve(k, j);
  }
  for (int k = kFirstUpperRow; k <= rows_; ++k) {
    vertex(k, 1) = solve(k, 1);
    vertex(k, 2) = solve(k, 2);
  }
  for (int row = kFirstUpperRow; row < rows_; ++row) {
    fit_upper_outer(row, -1);
    fit_upper_outer(row, +1);
    vertex(row, 0) = solve(row, 0);
    vertex(row, 3) = solve(row, 3);
  }
  vertex(rows_, 0) = solve(rows_, 0);
  vertex(rows_, 3) = solve(rows_, 3);
  return assemble();
}

SeatGrid Builder::assemble() const {
  SeatGrid g;
  g.rows = static_cast<uint32_t>(rows_);
  g.cols = 3;
  g.fitted_rows = g.rows;
  g.structure = structure_;
  if (s_.variant.leg_rest) g.structure |= SEAT_STRUCTURE_LEG_REST;
  g.floor_z = s_.floor_z;
  for (int k = 0; k <= rows_; ++k) {
    for (int j = 0; j < 4; ++j) g.vertices.push_back(vertex(k, j));
  }
  for (int r = 0; r < rows_; ++r) {
    int merged_plane = -1;
    for (int c = 0; c < 3; ++c) {
      GridFace face;
      face.part = r;
      face.column = c;
      const Segment& seg = seg_[r][c];
      if (seg.fitted) {
        face.kind = SEAT_FACE_SUPPORT;
        if (r < kLegRows && merged_[r] && merged_plane >= 0) {
          face.plane = merged_plane;
        } else {
          FittedPlane p;
          p.centre = seg.fit.plane.centre;
          p.normal = seg.fit.plane.normal;
          p.part = r;
          p.column = (r < kLegRows && merged_[r]) ? -1 : c;
          p.method = seg.fit.method;
          p.supported_weight = seg.fit.supported_weight / index_.importance_scale;
          face.plane = static_cast<int32_t>(g.planes.size());
          g.planes.push_back(p);
          if (r < kLegRows && merged_[r]) merged_plane = face.plane;
        }
      }
      g.faces.push_back(face);
    }
  }
  for (const Eigen::Vector3d& v : g.vertices) {
    if (!v.allFinite()) fail(SEAT_ERR_INTERNAL, "the template produced a non-finite vertex");
  }
  return g;
}

}  // namespace

SeatGrid build_advanced_template(const PosedBody& body, const std::vector<double>& importance,
                                 const std::vector<double>& softness, const FitSettings& settings,
                                 const Progress& progress) {
  Builder builder(body, importance, softness, settings, progress);
  return builder.build();
}

}  // namespace seat
