// Planar walls of any orientation with friction, and their control laws (prescribed, CNL, CNS).
#pragma once

#include <string>

#include "dem/vec3.hpp"

namespace aspi::dem {

/// How the wall's normal motion is decided each step.
enum class WallControl {
  prescribed,  ///< velocity imposed (fixed when zero)
  servo,       ///< CNL: normal velocity drives the measured stress to sigma_0
  spring,      ///< CNS: target sigma = sigma_0 + k_cns * dilation, then servo to it
};

/// An infinite plane through `point` whose unit normal `n` points into the particles: a sphere
/// at x is on the particle side when distance(x) = (x - point) . n > 0.
struct Wall {
  std::string name = "wall";
  Vec3 n{0.0, 0.0, 1.0};  ///< unit normal, pointing into the particles
  Vec3 point;             ///< [m] a point of the plane; it moves with `velocity`
  Vec3 velocity;          ///< [m/s] wall velocity (its normal part is set by the control)
  int material = 0;       ///< index into the material table (its friction angle is used)
  WallControl control = WallControl::prescribed;
  double sigma_0 = 0.0;    ///< [Pa] target normal stress (servo) or initial stress (spring)
  double k_cns = 0.0;      ///< [Pa/m] CNS stiffness: d sigma / d dilation
  double gain = 0.0;       ///< [m/(s Pa)] servo gain
  double max_speed = 0.0;  ///< [m/s] servo speed limit (0: none)
  Vec3 point_0;            ///< [m] `point` when the control started (dilation reference)
  double area = 0.0;       ///< [m^2] loaded area for stresses (axis-aligned: set by the engine)
  /// Whether the wall touches clump members too (false: free spheres only, e.g. a rigid box
  /// wall that a driven interface clump passes beneath). Not in the checkpoint: the drivers
  /// set it again after loading.
  bool acts_on_members = true;

  // measured in the last step
  Vec3 force;          ///< [N] total force of the particles on the wall
  double sigma = 0.0;  ///< [Pa] normal stress on the wall, compression +

  /// The plane x[axis] = position with the particles on side +1 (x[axis] > position) or -1.
  static Wall axis_plane(int axis, int side, double position);
  /// The plane through `point` with normal along `normal` (normalised here, must be non-zero).
  static Wall plane(const Vec3& normal, const Vec3& point);

  /// [m] signed distance of x from the plane, positive on the particle side.
  double distance(const Vec3& x) const { return dot(x - point, n); }
  /// [m] the plane's offset along its normal: distance(x) = x . n - offset().
  double offset() const { return dot(point, n); }
  /// [m] dilation: outward motion of the wall since point_0 (away from the particles).
  double dilation() const { return dot(point_0 - point, n); }
  /// The axis the normal lies along (0, 1, 2), or -1 for a tilted wall.
  int aligned_axis() const;
  /// [Pa] current target stress of the control.
  double target_stress() const {
    return control == WallControl::spring ? sigma_0 + k_cns * dilation() : sigma_0;
  }
  /// Sets the normal velocity from the control law (servo and spring) for the next step; the
  /// tangential part of `velocity` is kept.
  void update_control();
};  // struct Wall

}  // namespace aspi::dem
