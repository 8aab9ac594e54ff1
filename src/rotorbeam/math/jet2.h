#pragma once
// Second-order forward automatic differentiation: a value with its gradient and Hessian in N
// variables, i.e. the Taylor polynomial of degree 2 carried through every operation. It gives
// the numbers of first-order AD nested in itself (Eigen's AutoDiffScalar of AutoDiffScalar)
// without their redundancy (the nested form carries the gradient twice and builds each
// Hessian entry from temporaries): the corotational frame's second derivatives
// (beam/strain_energy.cc) cost a third as much. Usable as an Eigen scalar (NumTraits below).

#include <Eigen/Core>
#include <cmath>

namespace rotorbeam {

template <int N>
struct Jet2 {
  using Vector = Eigen::Matrix<double, N, 1>;
  using Matrix = Eigen::Matrix<double, N, N>;
  double v = 0;
  Vector g = Vector::Zero();
  Matrix h = Matrix::Zero();

  Jet2() = default;
  Jet2(double value) : v(value) {}  // NOLINT: a constant converts implicitly, as in Eigen
  /// The variable i of N at the value x.
  static Jet2 Variable(double x, int i) {
    Jet2 a(x);
    a.g(i) = 1;
    return a;
  }

  Jet2& operator+=(const Jet2& b) {
    v += b.v;
    g += b.g;
    h += b.h;
    return *this;
  }
  Jet2& operator-=(const Jet2& b) {
    v -= b.v;
    g -= b.g;
    h -= b.h;
    return *this;
  }
  Jet2& operator*=(const Jet2& b) { return *this = *this * b; }
  Jet2& operator/=(const Jet2& b) { return *this = *this / b; }

  // (ab)'' = a'' b + a b'' + a' b'^T + b' a'^T
  friend Jet2 operator*(const Jet2& a, const Jet2& b) {
    Jet2 c;
    c.v = a.v * b.v;
    c.g = a.v * b.g + b.v * a.g;
    c.h = a.v * b.h + b.v * a.h;
    c.h.noalias() += a.g * b.g.transpose();
    c.h.noalias() += b.g * a.g.transpose();
    return c;
  }
  friend Jet2 operator+(Jet2 a, const Jet2& b) { return a += b; }
  friend Jet2 operator-(Jet2 a, const Jet2& b) { return a -= b; }
  friend Jet2 operator-(Jet2 a) {
    a.v = -a.v;
    a.g = -a.g;
    a.h = -a.h;
    return a;
  }
  friend Jet2 operator*(Jet2 a, double s) {
    a.v *= s;
    a.g *= s;
    a.h *= s;
    return a;
  }
  friend Jet2 operator*(double s, Jet2 a) { return a * s; }
  friend Jet2 operator/(const Jet2& a, double s) { return a * (1 / s); }
  friend Jet2 operator+(Jet2 a, double s) {
    a.v += s;
    return a;
  }
  friend Jet2 operator+(double s, Jet2 a) { return a + s; }
  friend Jet2 operator-(Jet2 a, double s) { return a + (-s); }
  friend Jet2 operator-(double s, const Jet2& a) { return -a + s; }
  friend Jet2 operator/(const Jet2& a, const Jet2& b) { return a * Inverse(b); }
  friend Jet2 operator/(double s, const Jet2& b) { return s * Inverse(b); }

  // Comparison by value (the branches of the functions differentiated, near zero angles).
  friend bool operator<(const Jet2& a, double s) { return a.v < s; }

  // f(a) from f(a.v), f'(a.v), f''(a.v): g = f' a', h = f' a'' + f'' a' a'^T.
  static Jet2 Chain(const Jet2& a, double f, double df, double d2f) {
    Jet2 c;
    c.v = f;
    c.g = df * a.g;
    c.h = df * a.h;
    c.h.noalias() += d2f * (a.g * a.g.transpose());
    return c;
  }
  static Jet2 Inverse(const Jet2& b) {
    const double r = 1 / b.v;
    return Chain(b, r, -r * r, 2 * r * r * r);
  }
  friend Jet2 sqrt(const Jet2& a) {
    const double s = std::sqrt(a.v);
    return Chain(a, s, 0.5 / s, -0.25 / (s * a.v));
  }
  friend Jet2 sin(const Jet2& a) { return Chain(a, std::sin(a.v), std::cos(a.v), -std::sin(a.v)); }
  friend Jet2 cos(const Jet2& a) { return Chain(a, std::cos(a.v), -std::sin(a.v), -std::cos(a.v)); }
  friend Jet2 atan(const Jet2& a) {
    const double r = 1 / (1 + a.v * a.v);
    return Chain(a, std::atan(a.v), r, -2 * a.v * r * r);
  }
  // atan2 by atan of the smaller ratio, so that the quotient stays within [-1, 1].
  friend Jet2 atan2(const Jet2& y, const Jet2& x) {
    constexpr double kPi = 3.14159265358979323846;
    if (std::abs(x.v) >= std::abs(y.v)) {
      const Jet2 a = atan(y / x);
      return x.v >= 0 ? a : a + (y.v >= 0 ? kPi : -kPi);
    }
    return (y.v > 0 ? 0.5 * kPi : -0.5 * kPi) - atan(x / y);
  }
  friend Jet2 asin(const Jet2& a) {
    const double r = 1 / std::sqrt(1 - a.v * a.v);
    return Chain(a, std::asin(a.v), r, a.v * r * r * r);
  }
};

}  // namespace rotorbeam

namespace Eigen {
template <int N>
struct NumTraits<rotorbeam::Jet2<N>> : NumTraits<double> {
  using Real = rotorbeam::Jet2<N>;
  using NonInteger = rotorbeam::Jet2<N>;
  using Nested = rotorbeam::Jet2<N>;
  using Literal = double;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1 + N + N * N,
    AddCost = 1 + N + N * N,
    MulCost = 1 + 3 * N + 3 * N * N
  };
};
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<rotorbeam::Jet2<N>, double, BinaryOp> {
  using ReturnType = rotorbeam::Jet2<N>;
};
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<double, rotorbeam::Jet2<N>, BinaryOp> {
  using ReturnType = rotorbeam::Jet2<N>;
};
}  // namespace Eigen
