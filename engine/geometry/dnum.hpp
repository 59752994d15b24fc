#pragma once
// Dual numbers over two variables (u, v): a value f and its gradient d = (df/du, df/dv).
// The course differentiates its parametric surfaces with these (docs/course.md, "The surfaces"): evaluate the
// surface once on Dnum seeded with U = (u, (1,0)) and V = (v, (0,1)), and the partial
// derivatives come out exactly (to rounding), with no finite-difference step to choose.
#include <cmath>
#include <glm/vec2.hpp>

namespace motorka {

template <class T>
struct Dnum {
  T f{};
  glm::vec<2, T> d{};

  constexpr Dnum() = default;
  constexpr Dnum(T value, glm::vec<2, T> grad = {}) : f(value), d(grad) {}  // NOLINT: constants lift implicitly

  friend constexpr Dnum operator+(Dnum a, Dnum b) { return {a.f + b.f, a.d + b.d}; }
  friend constexpr Dnum operator-(Dnum a, Dnum b) { return {a.f - b.f, a.d - b.d}; }
  friend constexpr Dnum operator-(Dnum a) { return {-a.f, -a.d}; }
  friend constexpr Dnum operator*(Dnum a, Dnum b) { return {a.f * b.f, a.f * b.d + b.f * a.d}; }
  friend constexpr Dnum operator/(Dnum a, Dnum b) {
    return {a.f / b.f, (a.d * b.f - b.d * a.f) / (b.f * b.f)};
  }
};

using Dnum2 = Dnum<double>;

// Chain rule: g(a) with g' evaluated at a.f.
template <class T>
constexpr Dnum<T> chain(Dnum<T> a, T value, T derivative) {
  return {value, derivative * a.d};
}

template <class T> Dnum<T> Sin(Dnum<T> a) { return chain(a, std::sin(a.f), std::cos(a.f)); }
template <class T> Dnum<T> Cos(Dnum<T> a) { return chain(a, std::cos(a.f), -std::sin(a.f)); }
template <class T> Dnum<T> Tan(Dnum<T> a) {
  T c = std::cos(a.f);
  return chain(a, std::tan(a.f), T(1) / (c * c));
}
template <class T> Dnum<T> Exp(Dnum<T> a) {
  T e = std::exp(a.f);
  return chain(a, e, e);
}
template <class T> Dnum<T> Log(Dnum<T> a) { return chain(a, std::log(a.f), T(1) / a.f); }
template <class T> Dnum<T> Pow(Dnum<T> a, T n) {
  return chain(a, std::pow(a.f, n), n * std::pow(a.f, n - T(1)));
}
template <class T> Dnum<T> Sqrt(Dnum<T> a) {
  T s = std::sqrt(a.f);
  return chain(a, s, T(0.5) / s);
}
template <class T> Dnum<T> Sinh(Dnum<T> a) { return chain(a, std::sinh(a.f), std::cosh(a.f)); }
template <class T> Dnum<T> Cosh(Dnum<T> a) { return chain(a, std::cosh(a.f), std::sinh(a.f)); }
template <class T> Dnum<T> Tanh(Dnum<T> a) {
  T c = std::cosh(a.f);
  return chain(a, std::tanh(a.f), T(1) / (c * c));
}

}  // namespace motorka
