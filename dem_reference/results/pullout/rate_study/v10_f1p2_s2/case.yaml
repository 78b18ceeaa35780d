# Reduced pull-out (the suite's validate case): the thesis' Chapter 7 half model, coarse and short.
# The pipe clump is the thesis' rough pipe (4.5 mm spheres, axial spacing 4.24 mm, 1.2 degree
# rows), but zone A has f_s = 8 (d50 3 mm), so its R_n is 0.5 (R_n is normalised by d50 of zone A);
# a 51 mm pipe (the thesis' small-diameter case) in a 60 x 140 mm half section, two zones instead
# of Table 7.1's five, 4 spacings along the axis, and an 8 mm pull at 50 mm/s (25 times the
# thesis' 2 mm/s: a regression case, not shown quasi-static).
kind: pullout
title: reduced rough pull-out (D 51 mm, R_n 0.5 at f_s 8), lab-first set, 34 kPa, 8 mm
seed: 2
threads: 1
pipe:
  diameter: 51 mm
  sphere_diameter: 4.5 mm
  roughness: 0.5
  circumferential_spacing: 1.2 deg
  material:
    density: 7930 kg/m^3
    kn_over_r: 300 MPa
    ks_over_kn: 0.3
    friction: 17 deg
    rolling_stiffness: 0.7
    rolling_strength: 0.5
specimen:
  width: 60 mm
  height: 140 mm
  pipe_centre_height: 65 mm
  period: 17 mm
  d_min: 0.25 mm
  d_max: 0.5 mm
  porosity: 0.396
  top_bottom_friction: 90 deg
  zones:
    - {f_s: 8, thickness: 10 mm}
    - {f_s: 12}
soil:
  density: 2650 kg/m^3
  kn_over_r: 60 MPa
  ks_over_kn: 0.3
  friction: 22 deg
  rolling_stiffness: 0.8
  rolling_strength: 0.5
loading:
  # Top wall at sigma_c' - gamma' H_c0: the lab's crown depth 0.6 - 0.35 - 0.051 m.
  nominal_pressure: 34 kPa
  unit_weight: 17 kN/m^3
  crown_depth: 199 mm
  pull_velocity: 10 mm/s
  pull_displacement: 8 mm
equilibrium:
  unbalanced_force: 0.01
  top_wall_speed: 0.01 mm/s
output:
  history_every: 200
  checkpoint_every: 20000
  progress_every: 10 s
numerics:
  time_step_factor: 1
  pull_time_step_factor: 2
