// Wall planes and their control laws: CNL servo to a target stress and CNS spring.
#include "dem/wall.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aspi::dem {

Wall Wall::axis_plane(int axis, int side, double position) {
  if (axis < 0 || axis > 2 || (side != 1 && side != -1))
    throw std::invalid_argument("wall: axis must be 0..2 and side +1 or -1");
  Wall w;
  w.n = {};
  w.n[axis] = static_cast<double>(side);
  w.point[axis] = position;
  w.point_0 = w.point;
  return w;
}

Wall Wall::plane(const Vec3& normal, const Vec3& point) {
  const double len = norm(normal);
  if (!(len > 0.0) || !std::isfinite(len))
    throw std::invalid_argument("wall: the normal must be a finite non-zero vector");
  Wall w;
  w.n = (1.0 / len) * normal;
  w.point = point;
  w.point_0 = point;
  return w;
}

int Wall::aligned_axis() const {
  for (int k = 0; k < 3; ++k)
    if (std::fabs(n[k]) == 1.0 && n[(k + 1) % 3] == 0.0 && n[(k + 2) % 3] == 0.0) return k;
  return -1;
}

void Wall::update_control() {
  if (control == WallControl::prescribed) return;
  // Too much stress: move away from the particles (along -n), and conversely.
  double speed = gain * (sigma - target_stress());  // [m/s] outward
  if (max_speed > 0.0) speed = std::clamp(speed, -max_speed, max_speed);
  const double v_n = dot(velocity, n);  // [m/s] the normal part replaced
  velocity = velocity - v_n * n - speed * n;
}

}  // namespace aspi::dem
