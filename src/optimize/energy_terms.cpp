// Thesis 5.6 (eq. 5.2-5.5), 5.5 (the penalties) and 5.7 (eq. 5.6-5.14).
#include "optimize/energy_terms.h"

#include <Eigen/Geometry>
#include <cmath>

#include <ceres/autodiff_cost_function.h>
#include <ceres/dynamic_autodiff_cost_function.h>
#include <ceres/sized_cost_function.h>

#include "core/numeric.h"

namespace seat {
namespace {

// Below this |u x w| / (|u| |w|) an angle's arms are collinear and its
// derivative has no direction.
constexpr double kCollinear = 1e-12;

using Vec3 = Eigen::Vector3d;
using RowJacobian = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>;

Vec3 block(const double* const* p, int k) { return Vec3(p[k][0], p[k][1], p[k][2]); }

void put(double* out, const Vec3& v) {
  for (int i = 0; i < 3; ++i) out[i] = v[i];
}

// ---------------------------------------------------------------- analytic

class LaplacianAnalytic final : public ceres::CostFunction {
 public:
  LaplacianAnalytic(const std::vector<double>& w, double scale) : scale_(scale) {
    double sum = 0;
    for (double x : w) sum += x;
    for (double x : w) share_.push_back(x / sum);
    set_num_residuals(3);
    for (size_t k = 0; k <= w.size(); ++k) mutable_parameter_block_sizes()->push_back(3);
  }
  bool Evaluate(const double* const* p, double* r, double** jac) const override {
    Vec3 d = block(p, 0);
    for (size_t k = 0; k < share_.size(); ++k) d -= share_[k] * block(p, static_cast<int>(k + 1));
    for (int i = 0; i < 3; ++i) r[i] = scale_ * d[i];
    if (jac == nullptr) return true;
    // Eq. 5.7 for the vertex itself, eq. 5.8 for each neighbour.
    for (size_t k = 0; k <= share_.size(); ++k) {
      if (jac[k] == nullptr) continue;
      const double g = k == 0 ? scale_ : -scale_ * share_[k - 1];
      RowJacobian J(jac[k], 3, 3);
      J.setZero();
      J.diagonal().setConstant(g);
    }
    return true;
  }

 private:
  double scale_;
  std::vector<double> share_;  // w_j / sum w
};

class FaceAngleAnalytic final : public ceres::SizedCostFunction<5, 3, 3, 3, 3> {
 public:
  FaceAngleAnalytic(double regular, double max) : regular_(regular), max_(max) {}
  bool Evaluate(const double* const* p, double* r, double** jac) const override {
    const std::array<Vec3, 4> q = {block(p, 0), block(p, 1), block(p, 2), block(p, 3)};
    // d_alpha[k][m]: the derivative of the angle at corner k by vertex m.
    std::array<std::array<Vec3, 4>, 4> d_alpha;
    double sum = 0;
    for (int k = 0; k < 4; ++k) {
      const int a = (k + 3) % 4, c = (k + 1) % 4;
      Vec3 da, dc;
      const double alpha = corner_angle(q[a], q[k], q[c], jac ? &da : nullptr, jac ? &dc : nullptr);
      sum += alpha;
      r[1 + k] = max_ * (alpha - kPi);
      if (jac == nullptr) continue;
      for (auto& d : d_alpha[k]) d.setZero();
      d_alpha[k][a] = da;
      d_alpha[k][c] = dc;
      d_alpha[k][k] = -(da + dc);
    }
    r[0] = regular_ * (sum - 2 * kPi);
    if (jac == nullptr) return true;
    for (int m = 0; m < 4; ++m) {
      if (jac[m] == nullptr) continue;
      RowJacobian J(jac[m], 5, 3);
      Vec3 d_sum = Vec3::Zero();
      for (int k = 0; k < 4; ++k) {
        J.row(1 + k) = max_ * d_alpha[k][m].transpose();
        d_sum += d_alpha[k][m];
      }
      J.row(0) = regular_ * d_sum.transpose();
    }
    return true;
  }

 private:
  double regular_, max_;
};

class VertexDistanceAnalytic final : public ceres::SizedCostFunction<3, 3> {
 public:
  VertexDistanceAnalytic(const Vec3& original, double scale) : original_(original), scale_(scale) {}
  bool Evaluate(const double* const* p, double* r, double** jac) const override {
    for (int i = 0; i < 3; ++i) r[i] = scale_ * (p[0][i] - original_[i]);
    if (jac != nullptr && jac[0] != nullptr) {  // eq. 5.13
      RowJacobian J(jac[0], 3, 3);
      J.setZero();
      J.diagonal().setConstant(scale_);
    }
    return true;
  }

 private:
  Vec3 original_;
  double scale_;
};

class PlaneDistanceAnalytic final : public ceres::SizedCostFunction<4, 3, 3, 3, 3> {
 public:
  PlaneDistanceAnalytic(const Vec3& n, const std::array<double, 4>& o,
                        const std::array<double, 4>& s)
      : normal_(n), offsets_(o), scales_(s) {}
  bool Evaluate(const double* const* p, double* r, double** jac) const override {
    for (int k = 0; k < 4; ++k) r[k] = scales_[k] * (block(p, k).dot(normal_) - offsets_[k]);
    if (jac == nullptr) return true;
    for (int k = 0; k < 4; ++k) {  // eq. 5.14
      if (jac[k] == nullptr) continue;
      RowJacobian J(jac[k], 4, 3);
      J.setZero();
      J.row(k) = scales_[k] * normal_.transpose();
    }
    return true;
  }

 private:
  Vec3 normal_;
  std::array<double, 4> offsets_, scales_;
};

class MinEdgeAnalytic final : public ceres::SizedCostFunction<1, 3, 3> {
 public:
  MinEdgeAnalytic(double limit, double scale) : limit_(limit), scale_(scale) {}
  bool Evaluate(const double* const* p, double* r, double** jac) const override {
    const Vec3 e = block(p, 0) - block(p, 1);
    const double length = e.norm();
    const bool short_edge = length < limit_;
    r[0] = short_edge ? scale_ * (limit_ - length) : 0.0;
    if (jac == nullptr) return true;
    const Vec3 d = short_edge && length > 0 ? Vec3(-scale_ * e / length) : Vec3::Zero();
    if (jac[0] != nullptr) put(jac[0], d);
    if (jac[1] != nullptr) put(jac[1], -d);
    return true;
  }

 private:
  double limit_, scale_;
};

class BaseHeightAnalytic final : public ceres::SizedCostFunction<1, 3, 3> {
 public:
  explicit BaseHeightAnalytic(double scale) : scale_(scale) {}
  bool Evaluate(const double* const* p, double* r, double** jac) const override {
    const double below = p[0][2] - p[1][2];
    const bool active = below > 0;
    r[0] = active ? scale_ * below : 0.0;
    if (jac == nullptr) return true;
    const double g = active ? scale_ : 0.0;
    if (jac[0] != nullptr) put(jac[0], Vec3(0, 0, g));
    if (jac[1] != nullptr) put(jac[1], Vec3(0, 0, -g));
    return true;
  }

 private:
  double scale_;
};

class MinHeightAnalytic final : public ceres::SizedCostFunction<1, 3> {
 public:
  MinHeightAnalytic(double limit, double scale) : limit_(limit), scale_(scale) {}
  bool Evaluate(const double* const* p, double* r, double** jac) const override {
    const double below = limit_ - p[0][2];
    const bool active = below > 0;
    r[0] = active ? scale_ * below : 0.0;
    if (jac != nullptr && jac[0] != nullptr) put(jac[0], Vec3(0, 0, active ? -scale_ : 0.0));
    return true;
  }

 private:
  double limit_, scale_;
};

// ---------------------------------------------------------------- autodiff

template <typename T>
using Vec3T = Eigen::Matrix<T, 3, 1>;

template <typename T>
Vec3T<T> vec(const T* p) {
  return Vec3T<T>(p[0], p[1], p[2]);
}

// The same angle as corner_angle(); a collinear corner gets a constant, so
// its derivative is zero there too.
template <typename T>
T corner_angle_t(const Vec3T<T>& a, const Vec3T<T>& b, const Vec3T<T>& c) {
  using std::atan2;
  using std::sqrt;
  const Vec3T<T> u = a - b, w = c - b;
  const T cross2 = u.cross(w).squaredNorm();
  const T dot = u.dot(w);
  if (!(cross2 > kCollinear * kCollinear * u.squaredNorm() * w.squaredNorm())) {
    return dot < T(0) ? T(kPi) : T(0);
  }
  return atan2(sqrt(cross2), dot);
}

struct LaplacianFunctor {
  std::vector<double> share;
  double scale;
  template <typename T>
  bool operator()(T const* const* p, T* r) const {
    Vec3T<T> d = vec(p[0]);
    for (size_t k = 0; k < share.size(); ++k) d -= T(share[k]) * vec(p[k + 1]);
    for (int i = 0; i < 3; ++i) r[i] = T(scale) * d[i];
    return true;
  }
};

struct FaceAngleFunctor {
  double regular, max;
  template <typename T>
  bool operator()(const T* p0, const T* p1, const T* p2, const T* p3, T* r) const {
    const std::array<Vec3T<T>, 4> q = {vec(p0), vec(p1), vec(p2), vec(p3)};
    T sum(0);
    for (int k = 0; k < 4; ++k) {
      const T alpha = corner_angle_t(q[(k + 3) % 4], q[k], q[(k + 1) % 4]);
      sum += alpha;
      r[1 + k] = T(max) * (alpha - T(kPi));
    }
    r[0] = T(regular) * (sum - T(2 * kPi));
    return true;
  }
};

struct VertexDistanceFunctor {
  Vec3 original;
  double scale;
  template <typename T>
  bool operator()(const T* p, T* r) const {
    for (int i = 0; i < 3; ++i) r[i] = T(scale) * (p[i] - T(original[i]));
    return true;
  }
};

struct PlaneDistanceFunctor {
  Vec3 normal;
  std::array<double, 4> offsets, scales;
  template <typename T>
  bool operator()(const T* p0, const T* p1, const T* p2, const T* p3, T* r) const {
    const std::array<const T*, 4> p = {p0, p1, p2, p3};
    for (int k = 0; k < 4; ++k) {
      T d(-offsets[k]);
      for (int i = 0; i < 3; ++i) d += p[k][i] * T(normal[i]);
      r[k] = T(scales[k]) * d;
    }
    return true;
  }
};

struct MinEdgeFunctor {
  double limit, scale;
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    using std::sqrt;
    const T length2 = (vec(a) - vec(b)).squaredNorm();
    if (!(length2 < T(limit * limit))) {
      r[0] = T(0);
    } else if (!(length2 > T(0))) {
      r[0] = T(scale * limit);
    } else {
      r[0] = T(scale) * (T(limit) - sqrt(length2));
    }
    return true;
  }
};

struct BaseHeightFunctor {
  double scale;
  template <typename T>
  bool operator()(const T* base, const T* v, T* r) const {
    const T below = base[2] - v[2];
    r[0] = below > T(0) ? T(scale) * below : T(0);
    return true;
  }
};

struct MinHeightFunctor {
  double limit, scale;
  template <typename T>
  bool operator()(const T* v, T* r) const {
    const T below = T(limit) - v[2];
    r[0] = below > T(0) ? T(scale) * below : T(0);
    return true;
  }
};

template <typename Functor, int Residuals, int... Blocks>
std::unique_ptr<ceres::CostFunction> autodiff(Functor f) {
  return std::make_unique<ceres::AutoDiffCostFunction<Functor, Residuals, Blocks...>>(
      new Functor(std::move(f)));
}

}  // namespace

double corner_angle(const Vec3& a, const Vec3& b, const Vec3& c, Vec3* d_a, Vec3* d_c) {
  const Vec3 u = a - b, w = c - b;
  const Vec3 cross = u.cross(w);
  const double lu = u.norm(), lw = w.norm(), s = cross.norm();
  const bool collinear = !(s > kCollinear * lu * lw);
  const double alpha = collinear ? (u.dot(w) < 0 ? kPi : 0.0) : std::atan2(s, u.dot(w));
  if (d_a == nullptr || d_c == nullptr) return alpha;
  if (collinear) {
    d_a->setZero();
    d_c->setZero();
    return alpha;
  }
  // Eq. 5.9-5.11 without the 1 / sqrt(1 - cos^2) that blows up near pi: the
  // derivative by an arm's far end is the unit vector in the angle's plane,
  // perpendicular to that arm and away from the other one, over its length.
  const Vec3 n = cross / s;
  *d_a = -n.cross(u) / (lu * lu);
  *d_c = n.cross(w) / (lw * lw);
  return alpha;
}

std::unique_ptr<ceres::CostFunction> laplacian_cost(Derivatives d, const std::vector<double>& w,
                                                    double scale) {
  if (d == Derivatives::kAnalytic) return std::make_unique<LaplacianAnalytic>(w, scale);
  double sum = 0;
  for (double x : w) sum += x;
  auto* functor = new LaplacianFunctor{{}, scale};
  for (double x : w) functor->share.push_back(x / sum);
  auto cost = std::make_unique<ceres::DynamicAutoDiffCostFunction<LaplacianFunctor, 3>>(functor);
  for (size_t k = 0; k <= w.size(); ++k) cost->AddParameterBlock(3);
  cost->SetNumResiduals(3);
  return cost;
}

std::unique_ptr<ceres::CostFunction> face_angle_cost(Derivatives d, double regular, double max) {
  if (d == Derivatives::kAnalytic) return std::make_unique<FaceAngleAnalytic>(regular, max);
  return autodiff<FaceAngleFunctor, 5, 3, 3, 3, 3>({regular, max});
}

std::unique_ptr<ceres::CostFunction> vertex_distance_cost(Derivatives d, const Vec3& original,
                                                          double scale) {
  if (d == Derivatives::kAnalytic) return std::make_unique<VertexDistanceAnalytic>(original, scale);
  return autodiff<VertexDistanceFunctor, 3, 3>({original, scale});
}

std::unique_ptr<ceres::CostFunction> plane_distance_cost(Derivatives d, const Vec3& normal,
                                                         const std::array<double, 4>& offsets,
                                                         const std::array<double, 4>& scales) {
  if (d == Derivatives::kAnalytic) {
    return std::make_unique<PlaneDistanceAnalytic>(normal, offsets, scales);
  }
  return autodiff<PlaneDistanceFunctor, 4, 3, 3, 3, 3>({normal, offsets, scales});
}

std::unique_ptr<ceres::CostFunction> min_edge_cost(Derivatives d, double limit, double scale) {
  if (d == Derivatives::kAnalytic) return std::make_unique<MinEdgeAnalytic>(limit, scale);
  return autodiff<MinEdgeFunctor, 1, 3, 3>({limit, scale});
}

std::unique_ptr<ceres::CostFunction> base_height_cost(Derivatives d, double scale) {
  if (d == Derivatives::kAnalytic) return std::make_unique<BaseHeightAnalytic>(scale);
  return autodiff<BaseHeightFunctor, 1, 3, 3>({scale});
}

std::unique_ptr<ceres::CostFunction> min_height_cost(Derivatives d, double limit, double scale) {
  if (d == Derivatives::kAnalytic) return std::make_unique<MinHeightAnalytic>(limit, scale);
  return autodiff<MinHeightFunctor, 1, 3>({limit, scale});
}

}  // namespace seat
