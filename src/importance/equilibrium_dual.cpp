// Semismooth Newton with an Armijo line search on the 6-D dual
// (docs/importance.md, "The solver"). The dual is piecewise quadratic, so once the active
// generator set stops changing a full Newton step lands on the exact optimum;
// from l = 0 (where every generator counts as active and the generalised
// Hessian has full rank) this takes a handful of iterations.
#include "importance/equilibrium_dual.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/checked_fill.h"
#include "core/error.h"
#include "core/numeric.h"

namespace seat {
namespace {

// Normalised residual at which the solve stops: 1e-12 of M g for the force
// and of M g x 1 m for the torque, far inside the 1e-6 docs/importance.md
// asks for.
constexpr double kTolerance = 1e-12;
// Feasible problems keep |l| near 1..1e4 in these units. Past kLarge the
// iteration is tested each step for a proof that the dual is unbounded (no
// equilibrium); past kDiverged it gives up without one.
constexpr double kLargeMultiplier = 1e10;
constexpr double kDivergedMultiplier = 1e20;
constexpr double kArmijo = 1e-4;
constexpr double kRoundingGain = 1e-12;
constexpr int kMaxHalvings = 80;
constexpr int kMaxStagnant = 5;

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& r) {
  Eigen::Matrix3d c;
  c << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return c;
}

// The local coordinates (along m, t1, t2) of the generators, before scaling.
struct PointActivation {
  double along, across1, across2;  // m.u, t1.u, t2.u
};

// Inlined by hand-hint: these two run K N times per pass and the compiler
// otherwise keeps activation_of out of line.
#if defined(__GNUC__)
#  define SEAT_HOT_INLINE inline __attribute__((always_inline))
#else
#  define SEAT_HOT_INLINE inline
#endif

SEAT_HOT_INLINE PointActivation activation_of(const SupportPoint& p, const Vector6d& l) {
  const Eigen::Vector3d u = l.head<3>() + l.tail<3>().cross(p.lever);
  return {p.direction.dot(u), p.tangent1.dot(u), p.tangent2.dot(u)};
}

SEAT_HOT_INLINE double generator_activation(const FrictionPyramid& f, const PointActivation& a,
                                            int j) {
  return f.scale * (a.along + f.mu_cos[j] * a.across1 + f.mu_sin[j] * a.across2);
}

struct Linearisation {
  double value;       // the dual's value
  Vector6d residual;  // the dual's gradient, b - sum beta a
  Matrix6d hessian;   // minus the generalised Hessian: sum over active (w/2) a a^T
};

// The Hessian of fully active points. Such a point (K generators all active,
// most of the loaded region) has the moment
// sum_j e_j e_j^T = K c^2 ((1 - mu^2/2) m m^T + (mu^2/2) I), so its 6x6 block
// needs only m, q = r x m and r: those go into a few running sums.
struct HessianSums {
  Eigen::Matrix3d mm = Eigen::Matrix3d::Zero(), qm = Eigen::Matrix3d::Zero(),
                  qq = Eigen::Matrix3d::Zero();      // sum alpha m m^T, q m^T, q q^T
  double iso = 0;                                    // sum beta
  Eigen::Vector3d iso_r = Eigen::Vector3d::Zero();   // sum beta r
  Eigen::Matrix3d iso_rr = Eigen::Matrix3d::Zero();  // sum beta r r^T
  double iso_r2 = 0;                                 // sum beta |r|^2

  void add_full(const SupportPoint& p, double alpha, double beta) {
    const Eigen::Vector3d q = p.lever.cross(p.direction);
    mm.noalias() += alpha * p.direction * p.direction.transpose();
    qm.noalias() += alpha * q * p.direction.transpose();
    qq.noalias() += alpha * q * q.transpose();
    iso += beta;
    iso_r += beta * p.lever;
    iso_rr.noalias() += beta * p.lever * p.lever.transpose();
    iso_r2 += beta * p.lever.squaredNorm();
  }

  Matrix6d assemble() const {
    // [r]x I = [r]x and [r]x [r]x^T = |r|^2 I - r r^T, summed with beta.
    const Eigen::Matrix3d ff = mm + iso * Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d tf = qm + cross_matrix(iso_r);
    const Eigen::Matrix3d tt = qq + iso_r2 * Eigen::Matrix3d::Identity() - iso_rr;
    Matrix6d h;
    h << ff, tf.transpose(), tf, tt;
    return h;
  }
};

// The weights of a point's fully-active moment (see HessianSums).
void full_moment_weights(const FrictionPyramid& f, double weight, double& alpha, double& beta) {
  const double g = 0.5 * weight * f.scale * f.scale * f.edges;
  const double mu2 = f.mu * f.mu;
  alpha = g * (1.0 - 0.5 * mu2);
  beta = g * 0.5 * mu2;
}

// The Hessian with every generator of every point active. A fully-active
// point's block does not depend on l, so each iteration starts from this sum
// and corrects only the points that are not fully active (the edge of the
// loaded region and the unloaded rest), instead of rebuilding it.
Matrix6d all_active_hessian(const DualProblem& problem) {
  HessianSums sums;
  const auto& points = *problem.points;
  for (size_t i = 0; i < points.size(); ++i) {
    check_cancel_every(problem.progress, i);
    double alpha, beta;
    full_moment_weights(problem.pyramid, problem.weight[i], alpha, beta);
    sums.add_full(points[i], alpha, beta);
  }
  return sums.assemble();
}

// The 6-D generators of a point's basis vectors, [b; r x b] for b = m, t1, t2:
// any generator of the point is a combination of these three columns.
Eigen::Matrix<double, 6, 3> basis_generators(const SupportPoint& p) {
  Eigen::Matrix<double, 6, 3> g;
  g.col(0) << p.direction, p.lever.cross(p.direction);
  g.col(1) << p.tangent1, p.lever.cross(p.tangent1);
  g.col(2) << p.tangent2, p.lever.cross(p.tangent2);
  return g;
}

// With `record`, each point's force and largest activation go into it, so
// the accepted pass leaves the solution's forces behind at no extra cost.
Linearisation linearise(const DualProblem& problem, const Matrix6d& all_active, const Vector6d& l,
                        std::vector<PointForce>* record) {
  const FrictionPyramid& f = problem.pyramid;
  const auto& points = *problem.points;
  const double mu2 = f.mu * f.mu;
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
  double penalty = 0;
  Matrix6d correction = Matrix6d::Zero();
  for (size_t i = 0; i < points.size(); ++i) {
    check_cancel_every(problem.progress, i);
    const SupportPoint& p = points[i];
    const PointActivation a = activation_of(p, l);
    // Over the active generators v_j = (1, mu cos, mu sin): sum s_j v_j,
    // sum s_j^2, and the moments of v_j v_j^T.
    double sigma0 = 0, sigma1 = 0, sigma2 = 0, squares = 0;
    double m_c = 0, m_s = 0, m_cc = 0, m_cs = 0, m_ss = 0;
    double largest = -std::numeric_limits<double>::infinity();
    int active = 0;
    for (int j = 0; j < f.edges; ++j) {
      const double sj = generator_activation(f, a, j);
      largest = std::max(largest, sj);
      if (sj < 0) continue;
      const double c = f.mu_cos[j], sn = f.mu_sin[j];
      ++active;
      squares += sj * sj;
      sigma0 += sj;
      sigma1 += sj * c;
      sigma2 += sj * sn;
      m_c += c;
      m_s += sn;
      m_cc += c * c;
      m_cs += c * sn;
      m_ss += sn * sn;
    }
    const double half_w = 0.5 * problem.weight[i];
    if (active != f.edges) {
      // This point's block minus its fully-active block, G (L - L_full) G^T.
      const double g = half_w * f.scale * f.scale;
      const double k = f.edges;
      Eigen::Matrix3d delta;
      delta << active - k, m_c, m_s,        //
          m_c, m_cc - 0.5 * k * mu2, m_cs,  //
          m_s, m_cs, m_ss - 0.5 * k * mu2;
      if (f.edges < 3) delta << active - k, 0, 0, 0, 0, 0, 0, 0, 0;
      const Eigen::Matrix<double, 6, 3> gen = basis_generators(p);
      correction.noalias() += gen * ((g * delta) * gen.transpose());
      if (active == 0) {
        if (record) (*record)[i] = {Eigen::Vector3d::Zero(), largest};
        continue;
      }
    }
    penalty += 0.5 * half_w * squares;
    // beta_j = (w/2) s_j and the point's force sum_j beta_j e_j in world axes.
    const Eigen::Vector3d point_force =
        (half_w * f.scale) * (sigma0 * p.direction + sigma1 * p.tangent1 + sigma2 * p.tangent2);
    force += point_force;
    torque += p.lever.cross(point_force);
    if (record) (*record)[i] = {point_force, largest};
  }
  Linearisation lin;
  lin.value = problem.wrench.dot(l) - penalty;
  lin.residual = problem.wrench;
  lin.residual.head<3>() -= force;
  lin.residual.tail<3>() -= torque;
  lin.hessian = all_active + correction;
  return lin;
}

bool converged(const Vector6d& residual) {
  return residual.head<3>().norm() <= kTolerance && residual.tail<3>().norm() <= kTolerance;
}

double residual_size(const Vector6d& residual) {
  return residual.head<3>().norm() + residual.tail<3>().norm();
}

// When the multiplier is large (a support that barely holds the body) the
// residual bottoms out at the rounding of sums of large terms, above
// kTolerance; such a point is accepted once Newton steps no longer gain
// anything measurable, if it is within the problem's acceptable residual.
bool acceptable(const DualProblem& problem, const Vector6d& residual) {
  return residual.head<3>().norm() <= problem.acceptable_force &&
         residual.tail<3>().norm() <= problem.acceptable_torque;
}

// Farkas: no equilibrium exists exactly when some direction d has b.d > 0
// and a_g.d <= 0 for every generator, so the dual grows without bound along
// it. A diverging multiplier points along such a direction; checking it turns
// "the iteration ran away" into a proof before the body is called
// unsupportable.
bool certifies_unbounded(const DualProblem& problem, const Vector6d& d) {
  if (!(problem.wrench.dot(d) > 0)) return false;
  const FrictionPyramid& f = problem.pyramid;
  const auto& points = *problem.points;
  for (size_t i = 0; i < points.size(); ++i) {
    check_cancel_every(problem.progress, i);
    const SupportPoint& p = points[i];
    const PointActivation a = activation_of(p, d);
    // |a_g| <= (1 + |r|) for unit e_j, so this bounds the angle to the cone.
    const double slack = 1e-9 * (1.0 + p.lever.norm());
    for (int j = 0; j < f.edges; ++j) {
      if (generator_activation(f, a, j) > slack) return false;
    }
  }
  return true;
}

}  // namespace

FrictionPyramid make_pyramid(bool frictionless, int edges, double mu) {
  FrictionPyramid f;
  if (frictionless) {
    f.mu_cos = {0.0};
    f.mu_sin = {0.0};
    return f;
  }
  f.edges = edges;
  f.mu = mu;
  f.scale = 1.0 / std::sqrt(1.0 + mu * mu);
  for (int j = 0; j < edges; ++j) {
    const double phi = 2.0 * kPi * j / edges;
    f.mu_cos.push_back(mu * std::cos(phi));
    f.mu_sin.push_back(mu * std::sin(phi));
  }
  return f;
}

namespace {

// The Newton iteration's state: the multiplier, its linearisation, and the
// forces at it (accepted) with room for a trial point's (scratch).
struct NewtonState {
  Vector6d l = Vector6d::Zero();
  Linearisation lin;
  std::vector<PointForce> accepted, scratch;

  // Moves to the trial point whose forces are in scratch.
  void take(const Vector6d& to, Linearisation trial) {
    l = to;
    lin = std::move(trial);
    accepted.swap(scratch);
  }
};

// A tiny ridge keeps the step defined when fewer than six independent
// generators are active; the line search then bounds it.
Vector6d newton_step(const Linearisation& lin) {
  const double trace = lin.hessian.trace();
  const double ridge = trace > 0 ? 1e-13 * trace : 1.0;
  return (lin.hessian + ridge * Matrix6d::Identity()).ldlt().solve(lin.residual);
}

// Near the optimum the gain a step promises falls below the rounding of the
// dual value itself; there the Newton step is taken as it is while it lowers
// the residual (the iteration is locally quadratic). When it stops doing so
// the residual is at its rounding floor: accepted if small enough (returns
// true), else taken a few more times before the solve gives up.
bool rounding_level_step(const DualProblem& problem, const Matrix6d& all_active,
                         const Vector6d& step, uint32_t it, int& stagnant, NewtonState& s) {
  Linearisation trial = linearise(problem, all_active, s.l + step, &s.scratch);
  if (residual_size(trial.residual) < residual_size(s.lin.residual)) {
    s.take(s.l + step, std::move(trial));
    return false;
  }
  if (acceptable(problem, s.lin.residual)) return true;
  if (++stagnant > kMaxStagnant) {
    fail(SEAT_ERR_NO_CONVERGENCE,
         "the equilibrium solve stalled at rounding level at iteration %u with a force "
         "residual of %g x M g",
         it, s.lin.residual.head<3>().norm());
  }
  s.take(s.l + step, std::move(trial));
  return false;
}

// Armijo backtracking from the full Newton step.
void line_search_step(const DualProblem& problem, const Matrix6d& all_active, const Vector6d& step,
                      double slope, uint32_t it, NewtonState& s) {
  double alpha = 1.0;
  int halvings = 0;
  Linearisation trial = linearise(problem, all_active, s.l + step, &s.scratch);
  while (trial.value < s.lin.value + kArmijo * alpha * slope) {
    alpha *= 0.5;
    if (++halvings > kMaxHalvings || !(slope > 0)) {
      fail(SEAT_ERR_NO_CONVERGENCE,
           "the equilibrium solve stalled at iteration %u with a force residual of %g "
           "x M g",
           it, s.lin.residual.head<3>().norm());
    }
    trial = linearise(problem, all_active, s.l + alpha * step, &s.scratch);
  }
  s.take(s.l + alpha * step, std::move(trial));
}

// A multiplier that keeps growing means no equilibrium, once certified.
void check_bounded(const DualProblem& problem, const Vector6d& l) {
  if (l.norm() < kLargeMultiplier) return;
  if (certifies_unbounded(problem, l.normalized())) {
    fail(SEAT_ERR_UNSUPPORTABLE,
         "the supported vertices cannot hold the body in equilibrium: no combination "
         "of pressure (and friction) on them balances its weight and torque about the "
         "centre of mass");
  }
  if (!(l.norm() < kDivergedMultiplier)) {
    fail(SEAT_ERR_NO_CONVERGENCE,
         "the equilibrium solve diverged (multiplier %g) without proof that no "
         "equilibrium exists: the support barely holds the body",
         l.norm());
  }
}

}  // namespace

// Each trial point is linearised in full: the line search almost always
// accepts the first (Newton) step, so its Hessian is the next iteration's and
// an iteration costs one pass over the points.
DualSolution solve_equilibrium_dual(const DualProblem& problem, uint32_t max_iterations) {
  const Matrix6d all_active = all_active_hessian(problem);
  NewtonState s;
  const Progress none;
  const Progress& progress = problem.progress != nullptr ? *problem.progress : none;
  const PointForce zero{Eigen::Vector3d::Zero(), 0.0};
  s.accepted = filled_checked(problem.points->size(), zero, progress);
  s.scratch = filled_checked(s.accepted.size(), zero, progress);
  s.lin = linearise(problem, all_active, s.l, &s.accepted);
  int stagnant = 0;
  uint32_t it = 0;
  for (;; ++it) {
    if (converged(s.lin.residual)) break;
    if (it == max_iterations) {
      fail(SEAT_ERR_NO_CONVERGENCE,
           "the equilibrium solve reached max_iterations (%u) with a force residual of "
           "%g x M g",
           max_iterations, s.lin.residual.head<3>().norm());
    }
    const Vector6d step = newton_step(s.lin);
    const double slope = s.lin.residual.dot(step);
    if (!(slope > kRoundingGain * (1.0 + std::abs(s.lin.value)))) {
      if (rounding_level_step(problem, all_active, step, it, stagnant, s)) break;
      continue;
    }
    line_search_step(problem, all_active, step, slope, it, s);
    check_bounded(problem, s.l);
  }
  DualSolution out;
  out.multiplier = s.l;
  out.residual = s.lin.residual;
  out.iterations = it;
  out.points = std::move(s.accepted);
  return out;
}

}  // namespace seat
