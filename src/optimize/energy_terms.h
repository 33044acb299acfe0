// The error metrics of the mesh optimisation (thesis 5.6, eq. 5.2-5.5) and the
// constraint penalties (5.5) as Ceres cost functions over vertex positions:
// every parameter block is one vertex (x, y, z). Each comes with the
// derivatives of 5.7 written out (eq. 5.6-5.14) or by Ceres's automatic
// differentiation of the same formula; the energy is the sum of the squared
// residuals, so a residual is sqrt(weight) times the thesis's difference.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

#include <ceres/cost_function.h>

namespace seat {

enum class Derivatives { kAnalytic, kAutomatic };

// The most vertices and residuals any term has: the work buffers are sized
// from these.
constexpr int kMaxTermVertices = 5;
constexpr int kMaxTermResiduals = 5;

// Eq. 5.2 for one vertex: blocks (v_i, then its neighbours), 3 residuals
// scale * (v_i - sum w_j v_j / sum w_j).
std::unique_ptr<ceres::CostFunction> laplacian_cost(Derivatives d,
                                                    const std::vector<double>& neighbour_weights,
                                                    double scale);

// Eq. 5.3 for one quad (blocks: its corners in order): residual 0 is
// regular_scale * (sum alpha - 2 pi), residuals 1-4 max_scale * (alpha_k - pi).
std::unique_ptr<ceres::CostFunction> face_angle_cost(Derivatives d, double regular_scale,
                                                     double max_scale);

// Eq. 5.4 for one vertex: scale * (v - original).
std::unique_ptr<ceres::CostFunction> vertex_distance_cost(Derivatives d,
                                                          const Eigen::Vector3d& original,
                                                          double scale);

// Eq. 5.5 for one quad: scales[k] * (<v_k, normal> - offsets[k]); the
// thesis's offsets are all <centre, normal>.
std::unique_ptr<ceres::CostFunction> plane_distance_cost(Derivatives d,
                                                         const Eigen::Vector3d& normal,
                                                         const std::array<double, 4>& offsets,
                                                         const std::array<double, 4>& scales);

// The planarity of one quad a, b, c, d (blocks: its corners in order):
// scale * signed_planarity(), smooth wherever the diagonals are not parallel.
std::unique_ptr<ceres::CostFunction> planarity_cost(Derivatives d, double scale);

// The minimal edge length of 5.5 as a penalty: scale * max(0, limit - |a - b|).
std::unique_ptr<ceres::CostFunction> min_edge_cost(Derivatives d, double limit, double scale);

// The base's top of 5.5 as a penalty: scale * max(0, z_base - z_v), blocks
// (a base vertex, v).
std::unique_ptr<ceres::CostFunction> base_height_cost(Derivatives d, double scale);

// The base's minimum of 5.5 as a penalty: scale * max(0, limit - z).
std::unique_ptr<ceres::CostFunction> min_height_cost(Derivatives d, double limit, double scale);

// The interior angle at b between the edges to a and c, and (when asked) its
// derivative with respect to a and c; with respect to b it is minus their sum.
double corner_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                    Eigen::Vector3d* d_a = nullptr, Eigen::Vector3d* d_c = nullptr);

// The distance between the quad's diagonals a-c and b-d over their mean
// length (grid/triangulated_validity.h, quad_planarity), signed: (b - a)
// along the unit normal of both diagonals. 0 where the diagonals are
// parallel or have no length. d_corner[k], when asked, is its derivative by
// corner k.
double signed_planarity(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& c, const Eigen::Vector3d& d,
                        std::array<Eigen::Vector3d, 4>* d_corner = nullptr);

}  // namespace seat
