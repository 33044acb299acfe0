// The layout of a detached armrest's sheet (docs/template.md, "The initial
// model"): which corner goes where, and which way its faces turn.
#include "grid/extra_faces.h"

#include <Eigen/Geometry>

namespace seat {
namespace {

// The sheet's vertex (row k, column j): k 0 the seat's edge, 1 the armrest's
// inner edge, 2 its outer edge; column j is the front or the back, whichever
// order puts the armrest's normal on its plane's side (the body's).
constexpr std::array<std::array<int, 2>, 3> kCorner = {{{-1, -1}, {0, 1}, {3, 2}}};  // front, back

struct SheetLayout {
  std::array<int, 2> side;  // per column: 0 front, 1 back
  // Row k > 0's corner (into DetachedArmrest::corners) in column j.
  int corner(int k, int j) const { return kCorner[k][side[j]]; }
};

SheetLayout sheet_layout(const SeatGrid& g, const DetachedArmrest& a) {
  // Face (1, 0) of the front-first order: inner front, outer front, outer back, inner back.
  const Eigen::Vector3d n = (a.corners[2] - a.corners[0]).cross(a.corners[1] - a.corners[3]);
  const bool back_first = n.dot(g.planes[a.plane].normal) < 0;
  return SheetLayout{{back_first ? 1 : 0, back_first ? 0 : 1}};
}

// The connector, then the armrest on `plane`.
std::array<GridFace, 2> sheet_faces(const DetachedArmrest& a, int32_t plane) {
  GridFace connector;  // kind SEAT_FACE_CONNECTOR, part none
  GridFace rest;
  rest.kind = SEAT_FACE_ARMREST;
  rest.part = a.part;
  rest.plane = plane;
  return {connector, rest};
}

}  // namespace

SeatGrid detached_sheet(const SeatGrid& g, const DetachedArmrest& a) {
  const SheetLayout s = sheet_layout(g, a);
  SeatGrid sheet;
  sheet.rows = 2;
  sheet.cols = 1;
  sheet.floor_z = g.floor_z;
  for (int k = 0; k < 3; ++k) {
    for (int j = 0; j < 2; ++j) {
      sheet.vertices.push_back(k == 0 ? g.vertices[a.seat_edge[s.side[j]]]
                                      : a.corners[s.corner(k, j)]);
    }
  }
  sheet.planes.push_back(g.planes[a.plane]);
  const std::array<GridFace, 2> faces = sheet_faces(a, 0);
  sheet.faces.assign(faces.begin(), faces.end());
  return sheet;
}

ExtraFaces extra_faces(const SeatGrid& g) {
  ExtraFaces out;
  const uint32_t base = static_cast<uint32_t>(g.vertices.size());
  for (const DetachedArmrest& a : g.detached) {
    const uint32_t first = base + static_cast<uint32_t>(out.vertices.size());
    for (const Eigen::Vector3d& c : a.corners) out.vertices.push_back(c);
    const SheetLayout s = sheet_layout(g, a);
    auto index = [&](int k, int j) {
      return k == 0 ? a.seat_edge[s.side[j]] : first + static_cast<uint32_t>(s.corner(k, j));
    };
    // Face (k, 0) of the sheet: v(k, 0), v(k + 1, 0), v(k + 1, 1), v(k, 1).
    for (int k = 0; k < 2; ++k)
      out.quads.push_back({index(k, 0), index(k + 1, 0), index(k + 1, 1), index(k, 1)});
    for (const GridFace& f : sheet_faces(a, a.plane)) out.faces.push_back(f);
  }
  return out;
}

}  // namespace seat
