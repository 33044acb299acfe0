// Exact orientation predicates after Shewchuk (1997): a floating-point filter
// with his error bounds, then the determinant as a nonoverlapping expansion
// (two-sum, two-product, grow and scale expansion, zero elimination).
#include "geometry/exact_predicates.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace seat {
namespace {

// Half an ulp of 1 (Shewchuk's epsilon) and his forward error bounds.
constexpr double kEps = 1.1102230246251565e-16;
constexpr double kOrient2dBound = (3.0 + 16.0 * kEps) * kEps;
constexpr double kOrient3dBound = (7.0 + 56.0 * kEps) * kEps;

// A sum of doubles whose components do not overlap, smallest first: its
// sign is that of its last (largest) component. Held inline: the longest
// one orient3d builds has 2 x 2 x 16 x 3 + 3 = 195 components (differences
// of 2, a cross term of 16, three products of 65), so 256 always suffice
// and no expansion touches the heap.
class Expansion {
 public:
  static constexpr int kCapacity = 256;
  Expansion() = default;
  Expansion(std::initializer_list<double> values) {
    for (double v : values) push_back(v);
  }
  Expansion(const Expansion& other) : n_(other.n_) { std::copy(other.c_, other.c_ + n_, c_); }
  Expansion& operator=(const Expansion& other) {
    n_ = other.n_;
    std::copy(other.c_, other.c_ + n_, c_);
    return *this;
  }
  void reserve(size_t) {}
  void push_back(double v) { c_[n_ < kCapacity - 1 ? n_++ : n_] = v; }
  void resize(size_t n) { n_ = static_cast<int>(n); }
  size_t size() const { return static_cast<size_t>(n_); }
  bool empty() const { return n_ == 0; }
  double operator[](size_t i) const { return c_[i]; }
  double& operator[](size_t i) { return c_[i]; }
  const double* begin() const { return c_; }
  const double* end() const { return c_ + n_; }
  double* begin() { return c_; }
  double* end() { return c_ + n_; }

 private:
  double c_[kCapacity];
  int n_ = 0;
};

void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bv = x - a, av = x - bv;
  y = (a - av) + (b - bv);
}

void fast_two_sum(double a, double b, double& x, double& y) {  // |a| >= |b|
  x = a + b;
  y = b - (x - a);
}

Expansion difference(double a, double b) {
  const double x = a - b;
  const double bv = a - x, av = x + bv;
  const double y = (a - av) + (bv - b);
  return y != 0 ? Expansion{y, x} : Expansion{x};
}

// e + b in place: each component written lands at or before the one read
// (zero elimination only closes gaps), so no copy is needed.
void grow(Expansion& e, double b) {
  size_t out = 0;
  double q = b;
  for (size_t i = 0; i < e.size(); ++i) {
    double sum = 0, error = 0;
    two_sum(q, e[i], sum, error);
    if (error != 0) e[out++] = error;
    q = sum;
  }
  if (q != 0 || out == 0) e[out++] = q;
  e.resize(out);
}

Expansion add(const Expansion& e, const Expansion& f) {
  Expansion h = e;
  for (double component : f) grow(h, component);
  return h;
}

Expansion negate(Expansion e) {
  for (double& component : e) component = -component;
  return e;
}

Expansion scale(const Expansion& e, double b) {
  Expansion h;
  h.reserve(2 * e.size());
  double q = e[0] * b;
  double error = std::fma(e[0], b, -q);
  if (error != 0) h.push_back(error);
  for (size_t i = 1; i < e.size(); ++i) {
    const double product = e[i] * b, product_error = std::fma(e[i], b, -product);
    double sum = 0;
    two_sum(q, product_error, sum, error);
    if (error != 0) h.push_back(error);
    fast_two_sum(product, sum, q, error);
    if (error != 0) h.push_back(error);
  }
  if (q != 0 || h.empty()) h.push_back(q);
  return h;
}

// Each partial product grown into h in place: the same grows as adding it
// to a copy of h, without the copy.
Expansion multiply(const Expansion& e, const Expansion& f) {
  Expansion h = {0.0};
  for (double component : f) {
    const Expansion part = scale(e, component);
    for (double x : part) grow(h, x);
  }
  return h;
}

int sign_of(const Expansion& e) {
  for (size_t i = e.size(); i-- > 0;) {
    if (e[i] != 0) return e[i] > 0 ? 1 : -1;
  }
  return 0;
}

int sign_of(double x) { return (x > 0) - (x < 0); }

// (p x q) for 2-component coordinates: p0 q1 - p1 q0.
Expansion cross_term(const Expansion& p0, const Expansion& q1, const Expansion& p1,
                     const Expansion& q0) {
  return add(multiply(p0, q1), negate(multiply(p1, q0)));
}

int orient3d_exact(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                   const Eigen::Vector3d& d) {
  const Expansion ux = difference(b.x(), a.x()), uy = difference(b.y(), a.y()),
                  uz = difference(b.z(), a.z());
  const Expansion vx = difference(c.x(), a.x()), vy = difference(c.y(), a.y()),
                  vz = difference(c.z(), a.z());
  const Expansion wx = difference(d.x(), a.x()), wy = difference(d.y(), a.y()),
                  wz = difference(d.z(), a.z());
  Expansion det = multiply(ux, cross_term(vy, wz, vz, wy));
  det = add(det, multiply(uy, cross_term(vz, wx, vx, wz)));
  det = add(det, multiply(uz, cross_term(vx, wy, vy, wx)));
  return sign_of(det);
}

// Three of the four points on one line parallel to an axis (two coordinates
// the same in all three): collinear, so all four are coplanar. The floor
// rectangle's sides give these: ring vertices along a side share its y (or
// x) and the floor's z, and most of the calls the filter cannot decide on a
// seat with a ground ring are such triples with a fourth point anywhere.
bool three_on_axis_line(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
  const Eigen::Vector3d* p[4] = {&a, &b, &c, &d};
  for (int left_out = 0; left_out < 4; ++left_out) {
    const Eigen::Vector3d* t[3];
    for (int k = 0, n = 0; k < 4; ++k)
      if (k != left_out) t[n++] = p[k];
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      if ((*t[0])[i] == (*t[1])[i] && (*t[0])[i] == (*t[2])[i] && (*t[0])[j] == (*t[1])[j] &&
          (*t[0])[j] == (*t[2])[j])
        return true;
    }
  }
  return false;
}

// Cases whose determinant is exactly zero without arithmetic: two of the
// points the same, or all four on one axis-aligned plane (a row of exact
// zero differences: a - b is 0 only when a == b). The mesh's shared
// vertices and the seat's floor (every ground vertex at the floor height)
// give most of the calls the filter cannot decide.
bool exactly_degenerate(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
  if (a == b || a == c || a == d || b == c || b == d || c == d) return true;
  for (int k = 0; k < 3; ++k)
    if (a[k] == b[k] && a[k] == c[k] && a[k] == d[k]) return true;
  return three_on_axis_line(a, b, c, d);
}

}  // namespace

int orient3d(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
             const Eigen::Vector3d& d) {
  const Eigen::Vector3d u = b - a, v = c - a, w = d - a;
  const double m1 = v.y() * w.z(), m2 = v.z() * w.y();
  const double m3 = v.z() * w.x(), m4 = v.x() * w.z();
  const double m5 = v.x() * w.y(), m6 = v.y() * w.x();
  const double det = u.x() * (m1 - m2) + u.y() * (m3 - m4) + u.z() * (m5 - m6);
  const double permanent = std::abs(u.x()) * (std::abs(m1) + std::abs(m2)) +
                           std::abs(u.y()) * (std::abs(m3) + std::abs(m4)) +
                           std::abs(u.z()) * (std::abs(m5) + std::abs(m6));
  const double bound = kOrient3dBound * permanent;
  if (det > bound || -det > bound) return sign_of(det);
  if (exactly_degenerate(a, b, c, d)) return 0;
  return orient3d_exact(a, b, c, d);
}

int orient2d(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const double left = (b.x() - a.x()) * (c.y() - a.y());
  const double right = (b.y() - a.y()) * (c.x() - a.x());
  const double det = left - right;
  const double bound = kOrient2dBound * (std::abs(left) + std::abs(right));
  if (det > bound || -det > bound) return sign_of(det);
  const Expansion e = cross_term(difference(b.x(), a.x()), difference(c.y(), a.y()),
                                 difference(b.y(), a.y()), difference(c.x(), a.x()));
  return sign_of(e);
}

}  // namespace seat
