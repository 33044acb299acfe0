// The Catmull-Clark limit surface of a quad grid as sparse matrices over its
// control vertices (docs/subdivide.md, "Stencils"; thesis 3.2): OpenSubdiv's
// limit stencils, built once per grid topology and sample set, so a surface
// point and its derivatives are S = A X, S_s = A_s X, S_t = A_t X.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cstdint>
#include <vector>

namespace seat {

using SparseRows = Eigen::SparseMatrix<double, Eigen::RowMajor>;

// A point of the limit surface: control face (r cols + c of a rows x cols
// grid of faces) and its parameters. s runs from the face's corner 0 to
// corner 1 (v(r, c) to v(r + 1, c)), t from corner 0 to corner 3 (v(r, c) to
// v(r, c + 1)), both in [0, 1].
struct LimitLocation {
  uint32_t face = 0;
  double s = 0, t = 0;
};

// One row per location, one column per control vertex (row-major grid,
// (rows + 1) x (cols + 1)).
struct LimitStencils {
  SparseRows position, ds, dt;
};

// The boundary is interpolated (OpenSubdiv's VTX_BOUNDARY_EDGE_AND_CORNER):
// the limit surface ends on the B-spline curve of the boundary polygon and
// passes through the grid's four corners. Throws SEAT_ERR_INTERNAL when
// OpenSubdiv does not return one stencil per location.
LimitStencils limit_stencils(uint32_t rows, uint32_t cols,
                             const std::vector<LimitLocation>& locations);

// The samples of the surface handed out: the vertices of the grid refined
// `per_face` times along each face edge, ((rows per_face) + 1) x
// ((cols per_face) + 1), row-major; sample (i, j) lies in face
// (min(i / per_face, rows - 1), min(j / per_face, cols - 1)).
std::vector<LimitLocation> grid_sample_locations(uint32_t rows, uint32_t cols, uint32_t per_face);

// The grid refined once by Catmull-Clark (OpenSubdiv's uniform refinement):
// (2 rows + 1) x (2 cols + 1) vertices, row-major, each a fixed combination
// of the grid's. Its limit surface is the grid's own.
SparseRows refine_once(uint32_t rows, uint32_t cols);

}  // namespace seat
