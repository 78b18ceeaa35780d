# Capillary scaling-law check, reduced (docs/theory.md section 8): f_s = 2, s = 500 kPa, gamma_t unscaled 0.073 N/m.
kind: triaxial
title: f_s = 2, s = 500 kPa, gamma_t unscaled 0.073 N/m
seed: 1
threads: 1
specimen:
  side: 0.2 mm
  d_min: 0.01 mm
  d_max: 0.02 mm
  f_s: 2
  porosity: 0.40
soil:
  density: 2650 kg/m^3
  kn_over_r: 60 MPa
  ks_over_kn: 0.3
  friction: 22 deg
  rolling_stiffness: 0.8
  rolling_strength: 0.8
  surface_tension: 0.073 N/m
loading:
  confining_stress: 34 kPa
  mode: triaxial
  strain_rate_per_s: 50
  axial_strain: 0.06
capillary:
  model: laplace_young
  suction: 500 kPa
  contact_angle: 0 deg
output:
  history_every: 500
