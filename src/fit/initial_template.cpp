// The initial template model (thesis 4.2, figure 4.3; docs/template.md, "The initial model").
#include "fit/initial_template.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.h"
#include "core/random.h"
#include "fit/body_directions.h"
#include "fit/fit_inputs.h"
#include "fit/plane_fitting.h"
#include "fit/segment_vertices.h"

namespace seat {
namespace {

constexpr double kFootprintMargin = 0.03;
// The headrest's foot lies at least this far above the upper back's top (m).
constexpr double kHeadrestGap = 0.03;

// The strip's faces (figure 4.3) from the floor up, the roles each supports,
// the template row whose direction it runs in, and its parent in the fitting
// hierarchy (-1: fitted on its own).
struct StripFace {
  int32_t part;
  uint32_t roles;
  int direction_row;
  int parent;
};

constexpr uint32_t bit(int32_t role) { return 1u << role; }

std::vector<StripFace> strip_faces(bool headrest) {
  std::vector<StripFace> f = {
      {SEAT_ROW_FEET, row_roles(SEAT_ROW_FEET, 0), SEAT_ROW_FEET, 1},
      {SEAT_ROW_SHINS, row_roles(SEAT_ROW_SHINS, 0), SEAT_ROW_SHINS, 2},
      {SEAT_ROW_SEAT, row_roles(SEAT_ROW_THIGHS, 0) | bit(SEAT_ROLE_PELVIS), SEAT_ROW_THIGHS, -1},
      {SEAT_ROW_LOWER_BACK, bit(SEAT_ROLE_SPINE_LOWER) | bit(SEAT_ROLE_SPINE_MIDDLE),
       SEAT_ROW_LOWER_BACK, 2},
      {SEAT_ROW_UPPER_BACK, row_roles(SEAT_ROW_UPPER_BACK, 0), SEAT_ROW_UPPER_BACK, 3},
  };
  if (headrest) {
    f.push_back(
        {SEAT_PART_HEADREST, bit(SEAT_ROLE_NECK) | bit(SEAT_ROLE_HEAD), SEAT_ROW_UPPER_BACK, -1});
  }
  return f;
}

// The hierarchy's order: the root (hips and thighs) first, each face after
// its parent.
constexpr int kFitOrder[] = {2, 1, 0, 3, 4, 5};

// The strip's grid rows (figure 4.3): faces 0-4 are the strip's first five
// (feet to upper back); with a headrest, face row 5 is the connector that
// rises from the upper back's top and face row 6 the headrest (strip face
// 5). Vertex row k joins face rows k - 1 and k.
constexpr uint32_t kMainFaces = 5;
constexpr int kHeadrestFace = 5;  // in strip_faces
constexpr uint32_t kConnectorRow = 5, kHeadrestRow = 6;
constexpr uint32_t kUpperBackTop = 5, kHeadrestFoot = 6, kHeadrestTop = 7;  // vertex rows

struct Fitted {
  PlaneFit fit;
  RowFrame frame;
};

// Each strip face's plane, in the hierarchy's order (4.2.2, 4.2.3).
std::vector<Fitted> fit_strip_planes(const PosedBody& body, const FitInputs& in,
                                     const std::vector<StripFace>& faces, uint64_t seed) {
  Random random(seed);
  std::vector<Fitted> fitted(faces.size());
  for (int i : kFitOrder) {
    if (i >= static_cast<int>(faces.size())) continue;
    const StripFace& face = faces[i];
    const int row = face.direction_row;
    const Eigen::Vector3d dir = row_direction(body, row, 0);
    const Eigen::Vector3d lat = lateral_axis(body, row);
    const Eigen::Vector3d support = support_normal(body, row, 0);
    const Selection sel = select_relevant(in.index, face.roles, support, in.total_importance);
    if (sel.ids.empty()) {
      fail(SEAT_ERR_UNSUPPORTED_POSE, "the initial template's face for part %d has no vertices",
           face.part);
    }
    SegmentPoints pts = make_segment_points(
        in.index, sel.ids, collision_vertices(in.index, face.roles), dir, lat, kFootprintMargin);
    PlaneContext ctx;  // eq. 4.8 against the parent
    if (face.parent >= 0) {
      ctx.has_parent = true;
      ctx.parent = fitted[face.parent].fit.plane;
    }
    fitted[i].fit = sel.weak ? fit_plane_along(pts, support, in.controls)
                             : fit_plane_ransac(pts, ctx, in.controls, random);
    fitted[i].frame = make_frame(fitted[i].fit.plane, dir, pts.relevant);
  }
  return fitted;
}

// Vertex row k's two vertices, half from the centre on the intersection
// line of strip faces below and above (-1: none, the row then ends at its
// face's edge). foot: where a face's lower edge may begin at the lowest,
// along its up axis (the headrest's, above the upper back's top).
void place_vertex_row(const std::vector<Fitted>& fitted, double half, uint32_t k, int below,
                      int above, SeatGrid& g, double foot = -1e300) {
  for (int j = 0; j < 2; ++j) {
    const double offset = j == 0 ? -half : half;
    std::vector<PointConstraint> cs;
    Eigen::Vector3d guess = Eigen::Vector3d::Zero();
    int n = 0;
    for (int f : {below, above}) {
      if (f < 0) continue;
      const RowFrame& fr = fitted[f].frame;
      const double along = f == below ? fr.hi : std::max(fr.lo, foot);
      const Eigen::Vector3d p = fr.centre + fr.side * offset + fr.up * along;
      cs.push_back({fitted[f].fit.plane.normal, fitted[f].fit.plane.centre, 1.0});
      cs.push_back({fr.side, p, 1.0});
      if (below < 0 || above < 0) cs.push_back({fr.up, p, 1.0});
      guess += p;
      ++n;
    }
    g.vertices[g.vertex_index(k, static_cast<uint32_t>(j))] = solve_vertex(cs, guess / n);
  }
}

// The headrest begins above the upper back's top, so its connector rises to
// it instead of folding back over the upper back (where the neck would have
// it start).
void place_headrest_rows(const std::vector<Fitted>& fitted, double half, SeatGrid& g) {
  const RowFrame& fr = fitted[kHeadrestFace].frame;
  double top = -1e300;
  for (uint32_t j = 0; j < 2; ++j)
    top = std::max(top, (g.vertices[g.vertex_index(kUpperBackTop, j)] - fr.centre).dot(fr.up));
  place_vertex_row(fitted, half, kHeadrestFoot, -1, kHeadrestFace, g, top + kHeadrestGap);
  place_vertex_row(fitted, half, kHeadrestTop, kHeadrestFace, -1, g);
}

// The strip face a grid face row lies on, or -1 for the headrest's connector.
int strip_face_of_row(uint32_t r) {
  if (r < kMainFaces) return static_cast<int>(r);
  if (r == kConnectorRow) return -1;  // no plane of its own
  return kHeadrestFace;
}

// importance_scale: the fit's weights are the importance times it
// (BodyIndex); the reported supported weight is in the caller's importance.
void add_strip_faces(const std::vector<Fitted>& fitted, const std::vector<StripFace>& faces,
                     double importance_scale, SeatGrid& g) {
  for (uint32_t r = 0; r < g.rows; ++r) {
    GridFace face;
    face.column = 1;
    const int strip = strip_face_of_row(r);
    if (strip >= 0) {
      FittedPlane p;
      p.centre = fitted[strip].fit.plane.centre;
      p.normal = fitted[strip].fit.plane.normal;
      p.part = faces[strip].part;
      p.method = fitted[strip].fit.method;
      p.supported_weight = fitted[strip].fit.supported_weight / importance_scale;
      face.kind = SEAT_FACE_SUPPORT;
      face.part = p.part;
      face.plane = static_cast<int32_t>(g.planes.size());
      g.planes.push_back(p);
    }
    g.faces.push_back(face);
  }
}

}  // namespace

SeatGrid build_initial_template(const PosedBody& body, const std::vector<double>& importance,
                                const std::vector<double>& softness, const FitSettings& s,
                                const Progress& progress) {
  const FitInputs in = make_fit_inputs(body, importance, softness, s, progress);
  const std::vector<StripFace> faces = strip_faces(s.headrest);
  const std::vector<Fitted> fitted = fit_strip_planes(body, in, faces, s.seed);
  // Two vertices on each intersection line at a fixed distance from the
  // centre (4.2.4): half the widest part.
  double half = 0;
  for (const Fitted& f : fitted) half = std::max(half, 0.5 * f.frame.width);
  const bool head = faces.size() > kMainFaces;
  SeatGrid g;
  g.cols = 1;
  g.rows = head ? kHeadrestRow + 1 : kMainFaces;
  g.fitted_rows = g.rows;
  g.floor_z = s.floor_z;
  if (head) g.structure |= SEAT_STRUCTURE_HEADREST;
  g.vertices.assign(static_cast<size_t>(g.rows + 1) * 2, Eigen::Vector3d::Zero());
  for (uint32_t k = 0; k <= kMainFaces; ++k) {
    place_vertex_row(fitted, half, k, k == 0 ? -1 : static_cast<int>(k) - 1,
                     k < kMainFaces ? static_cast<int>(k) : -1, g);
  }
  if (head) place_headrest_rows(fitted, half, g);
  add_strip_faces(fitted, faces, in.index.importance_scale, g);
  for (const Eigen::Vector3d& v : g.vertices) {
    if (!v.allFinite())
      fail(SEAT_ERR_INTERNAL, "the initial template produced a non-finite vertex");
  }
  return g;
}

}  // namespace seat
