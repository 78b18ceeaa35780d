// Finite rotations by their rotation vector: exponential and logarithm maps and the tangent
// operator between rotation-vector and spin variations, for any scalar type (double or an
// automatic-differentiation scalar), smooth through the zero rotation.
#pragma once

#include <cmath>
#include <utility>

#include <Eigen/Core>

namespace aspi::pipeline::rotation {

template <class S>
using Vec3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using Mat3 = Eigen::Matrix<S, 3, 3>;

/// Skew matrix of a: skew(a) b = a x b.
template <class S>
Mat3<S> skew(const Vec3<S>& a) {
  Mat3<S> W;
  W << S(0), -a[2], a[1], a[2], S(0), -a[0], -a[1], a[0], S(0);
  return W;
}

/// Axial vector of the skew part of M: vee((M - M^T) / 2).
template <class S>
Vec3<S> skew_axial(const Mat3<S>& M) {
  return Vec3<S>(M(2, 1) - M(1, 2), M(0, 2) - M(2, 0), M(1, 0) - M(0, 1)) * S(0.5);
}

namespace detail {
// Below this squared angle (rad^2) the coefficients come from their Taylor series in theta^2
// (truncation below 1e-20), so that derivatives stay finite at the zero rotation.
constexpr double kSeriesBelow = 1e-6;
using std::cos;
using std::sin;
using std::sqrt;
}  // namespace detail

/// The coefficients of exp_map: c1 = sin(t)/t, c2 = (1 - cos t)/t^2 at t = |psi|.
template <class S>
std::pair<S, S> exp_coefficients(const Vec3<S>& psi) {
  using namespace detail;
  const S a = psi.squaredNorm();
  if (a < kSeriesBelow)
    return {S(1) - a / S(6) + a * a / S(120), S(0.5) - a / S(24) + a * a / S(720)};
  const S t = sqrt(a);
  return {sin(t) / t, (S(1) - cos(t)) / a};
}

/// Rotation matrix exp(skew(psi)) of the rotation vector psi (rad): angle |psi| about psi,
/// right-hand rule (Rodrigues).
template <class S>
Mat3<S> exp_map(const Vec3<S>& psi) {
  const auto [c1, c2] = exp_coefficients(psi);
  const Mat3<S> W = skew(psi);
  return Mat3<S>::Identity() + c1 * W + c2 * (W * W);
}

/// exp_map(psi) v without the matrix: v + c1 psi x v + c2 psi x (psi x v).
template <class S, class V>
Vec3<S> rotate(const Vec3<S>& psi, const std::pair<S, S>& c, const V& v) {
  const Vec3<S> pv = psi.cross(v);
  return v + c.first * pv + c.second * psi.cross(pv);
}

/// The coefficients of spin_tangent: (1 - cos t)/t^2 and (t - sin t)/t^3 at t = |psi|.
template <class S>
std::pair<S, S> spin_tangent_coefficients(const Vec3<S>& psi) {
  using namespace detail;
  const S a = psi.squaredNorm();
  if (a < kSeriesBelow)
    return {S(0.5) - a / S(24) + a * a / S(720), S(1.0 / 6.0) - a / S(120) + a * a / S(5040)};
  const S t = sqrt(a);
  return {(S(1) - cos(t)) / a, (t - sin(t)) / (a * t)};
}

/// Tangent operator T(psi) of exp_map: the spin of a variation, d(R) R^T = skew(T(psi) dpsi)
/// with R = exp_map(psi); T = I + (1 - cos t)/t^2 W + (t - sin t)/t^3 W^2, W = skew(psi).
template <class S>
Mat3<S> spin_tangent(const Vec3<S>& psi) {
  const auto [c2, c3] = spin_tangent_coefficients(psi);
  const Mat3<S> W = skew(psi);
  return Mat3<S>::Identity() + c2 * W + c3 * (W * W);
}

/// T(psi)^T w without the matrix: w - c2 psi x w + c3 psi x (psi x w) (the skew part changes
/// sign in the transpose, W^2 does not).
template <class S>
Vec3<S> spin_tangent_transpose_times(const Vec3<S>& psi, const Vec3<S>& w) {
  const auto [c2, c3] = spin_tangent_coefficients(psi);
  const Vec3<S> pw = psi.cross(w);
  return w - c2 * pw + c3 * psi.cross(pw);
}

/// The coefficient (1 - (t/2) cot(t/2))/t^2 of spin_tangent_inverse at t = |psi|.
template <class S>
S spin_tangent_inverse_coefficient(const Vec3<S>& psi) {
  using namespace detail;
  const S a = psi.squaredNorm();
  if (a < kSeriesBelow) return S(1.0 / 12.0) + a / S(720) + a * a / S(30240);
  const S t = sqrt(a);
  return (S(1) - S(0.5) * t * sin(t) / (S(1) - cos(t))) / a;
}

/// Inverse of spin_tangent: dpsi = T^-1(psi) spin; T^-1 = I - W/2 + (1 - (t/2) cot(t/2))/t^2 W^2.
/// Valid for |psi| < 2 pi.
template <class S>
Mat3<S> spin_tangent_inverse(const Vec3<S>& psi) {
  const S c = spin_tangent_inverse_coefficient(psi);
  const Mat3<S> W = skew(psi);
  return Mat3<S>::Identity() - S(0.5) * W + c * (W * W);
}

/// T^-1(psi)^T f without the matrix: f + psi x f / 2 + c psi x (psi x f).
template <class S, class V>
Vec3<S> spin_tangent_inverse_transpose_times(const Vec3<S>& psi, const V& f) {
  const S c = spin_tangent_inverse_coefficient(psi);
  const Vec3<S> pf = psi.cross(f);
  return f + S(0.5) * pf + c * psi.cross(pf);
}

/// Rotation vector psi (rad) of the rotation matrix R, |psi| in [0, pi): the inverse of exp_map.
/// Accurate to round-off for angles up to about 3 rad; near pi the axis is ill-conditioned, so
/// callers keep angles well below it.
template <class S>
Vec3<S> log_map(const Mat3<S>& R) {
  using namespace detail;
  const Vec3<S> s = skew_axial(R);                            // sin(t) n
  const S c = S(0.5) * (R(0, 0) + R(1, 1) + R(2, 2) - S(1));  // cos(t)
  const S x = s.squaredNorm();                                // sin^2(t)
  S f;                                                        // t / sin(t)
  if (x < kSeriesBelow && c > S(0)) {
    f = S(1) + x / S(6) + S(3) * x * x / S(40);  // asin(y)/y, y^2 = x
  } else {
    using std::atan2;
    const S y = sqrt(x);
    f = atan2(y, c) / y;
  }
  return f * s;
}

}  // namespace aspi::pipeline::rotation
