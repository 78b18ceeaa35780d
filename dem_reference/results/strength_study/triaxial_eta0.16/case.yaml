# Capillary scaling-law check, reduced (the thesis's Chapter 7): prototype f_s = 1 (0.01-0.02 mm), dry, 34 kPa.
kind: triaxial
title: prototype f_s = 1 (0.01-0.02 mm), dry, 34 kPa
seed: 1
threads: 1
specimen:
  side: 0.2 mm
  d_min: 0.01 mm
  d_max: 0.02 mm
  f_s: 1
  porosity: 0.40
soil:
  density: 2650 kg/m^3
  kn_over_r: 60 MPa
  ks_over_kn: 0.3
  friction: 22 deg
  rolling_stiffness: 0.8
  rolling_strength: 0.16
  surface_tension: 0.073 N/m
loading:
  confining_stress: 34 kPa
  mode: triaxial
  strain_rate_per_s: 100
  axial_strain: 0.06
output:
  history_every: 500
