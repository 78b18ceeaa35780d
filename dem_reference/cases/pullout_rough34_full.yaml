# The thesis' full pull-out model (Chapter 7, Table 7.1): rough pipe (R_n 1.01), Rough-34, dry sand,
# the lab-first micro-parameters (rolling strength 0.5, pipe friction 17 deg). About 150,000
# spheres; at the thesis' 2 mm/s a 20 mm pull is about 7 million steps (see README: weeks on this
# machine); run it checkpointed and continue with --resume.
kind: pullout
title: Rough-34 full thesis model (Table 7.1 zones A-E), lab-first set, 20 mm at 5 mm/s, pull step 2
seed: 1
threads: 2
pipe:
  diameter: 102 mm
  sphere_diameter: 4.5 mm
  # R_n by d50 of zone A (1.5 mm at f_s = 4): axial spacing 4.25 mm, 8 spacings in 34 mm.
  roughness: 1.01
  circumferential_spacing: 1.2 deg
  material:
    density: 7930 kg/m^3
    kn_over_r: 300 MPa
    ks_over_kn: 0.3
    friction: 17 deg
    rolling_stiffness: 0.7
    rolling_strength: 0.5
specimen:
  width: 300 mm
  height: 710 mm
  pipe_centre_height: 350 mm
  # about 23 d50 of zone A, rounded to a whole number of axial spacings
  period: 34 mm
  d_min: 0.25 mm
  d_max: 0.5 mm
  porosity: 0.396
  top_bottom_friction: 90 deg
  # Table 7.1: scaling factor and minimum thickness of zones A-E (E fills the rest).
  zones:
    - {f_s: 4, thickness: 24 mm}
    - {f_s: 6, thickness: 25 mm}
    - {f_s: 9, thickness: 50 mm}
    - {f_s: 13.5, thickness: 50 mm}
    - {f_s: 20.25, thickness: 100 mm}
soil:
  density: 2650 kg/m^3
  kn_over_r: 60 MPa
  ks_over_kn: 0.3
  friction: 22 deg
  rolling_stiffness: 0.8
  rolling_strength: 0.5
loading:
  # Top wall at sigma_c' - gamma' H_c0 with the lab's crown depth 0.6 - 0.35 - 0.051 m and its
  # dry unit weight 17.0 kN/m^3.
  nominal_pressure: 34 kPa
  unit_weight: 17 kN/m^3
  crown_depth: 199 mm
  # 2.5 times the thesis's 2 mm/s: on the reduced case 5 mm/s keeps the peak within 1.3 % and
  # T within 2 % of the 2 mm/s curve at every 0.1 mm (results/pullout/rate_study/), and the
  # shear band's inertial number does not depend on the grain size.
  pull_velocity: 5 mm/s
  pull_displacement: 20 mm
equilibrium:
  unbalanced_force: 0.01
  top_wall_speed: 0.01 mm/s
  max_steps: 5000000
numerics:
  # The pull takes twice the equilibrium's step: on the reduced case one packing pulled with
  # both gives the same peak to 0.1 % (results/pullout/rate_study/).
  pull_time_step_factor: 2
output:
  history_every: 2000
  snapshot_every: 500000
  checkpoint_every: 50000
  progress_every: 60 s
