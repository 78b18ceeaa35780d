// ASCE (1984) axial spring: sand, clay (alpha) and the bilinear t-u curve (docs/theory.md section
// 5).
#pragma once

namespace aspi::guidelines {

/// Axial resistance per unit length in sand, T = pi*D*(1 + K0)/2*sigma_c'*tan(delta) [N/m].
/// @param D pipe outside diameter [m], > 0
/// @param sigma_c effective vertical stress at the pipe centre, gamma'*H_c [Pa], compression +, >=
/// 0
/// @param K0 at-rest earth pressure coefficient [-], > 0
/// @param delta interface friction angle [rad], 0 <= delta < pi/2 (ASCE: 0.5-1.0 phi')
double asce1984_sand_T(double D, double sigma_c, double K0, double delta);

/// Axial resistance per unit length in clay (alpha method), T = pi*D*alpha*c_u [N/m].
/// @param D pipe outside diameter [m], > 0
/// @param alpha adhesion factor [-], 0 <= alpha <= 1
/// @param c_u undrained shear strength [Pa], >= 0
double asce1984_clay_T(double D, double alpha, double c_u);

/// Bilinear (elastic-perfectly plastic) spring t(u) = T*u/(0.5*u_c) for |u| < 0.5*u_c and
/// T*sign(u) beyond [N/m]; odd in u, so it also serves for pushes. ASCE's u_c: 3 mm dense sand,
/// 5 mm loose sand, 5-10 mm clay (the resistance is reached at half of it).
/// @param u relative axial displacement of pipe and soil [m], sign gives the direction
/// @param T ultimate resistance [N/m], >= 0
/// @param u_c critical displacement [m], > 0
double asce1984_bilinear_t(double u, double T, double u_c);

}  // namespace aspi::guidelines
