# Full-size calibrated interface direct shear (science.md section 6: 60 x 60 x 20 mm, f_s = 4), rough surface.
kind: direct_shear
title: calibrated full-size rough interface (R_n 1.01), CNL 50 kPa
seed: 1
threads: 1
specimen:
  length: 60 mm
  width: 60 mm
  height: 20 mm
  d_min: 1 mm
  d_max: 2 mm
  porosity: 0.38
soil:
  density: 2650 kg/m^3
  kn_over_r: 60 MPa
  ks_over_kn: 0.3
  friction: 22 deg
  rolling_stiffness: 0.8
  rolling_strength: 0.8
interface:
  sphere_diameter: 4.5 mm
  roughness: 1.01
  material:
    kn_over_r: 300 MPa
    ks_over_kn: 0.3
    friction: 20 deg
    rolling_stiffness: 0.7
    rolling_strength: 0.8
loading:
  control: cnl
  normal_stress: 50 kPa
  velocity: 20 mm/s
  displacement: 5 mm
output:
  history_every: 1000
  checkpoint_every: 50000
