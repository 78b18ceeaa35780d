# Full-size calibrated interface direct shear (the thesis's Chapter 7: 60 x 60 x 20 mm, f_s = 4), rough surface.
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
  # I_D 85 % (the thesis) on the thesis' simulated porosity range 0.373-0.499 (by void ratio:
  # e = 0.996 - 0.85 (0.996 - 0.595) = 0.655); the radius-expansion target (0.38 before issue 4).
  porosity: 0.396
soil:
  density: 2650 kg/m^3
  kn_over_r: 60 MPa
  ks_over_kn: 0.3
  friction: 22 deg
  rolling_stiffness: 0.8
  rolling_strength: 0.4
interface:
  sphere_diameter: 4.5 mm
  roughness: 1.01
  # The thesis' pipe clump: 1.2 degree circumferential spacing (51 mm x 0.0209 = 1.07 mm), i.e.
  # rows across the shear direction (a square grid before issue 4).
  across_spacing: 1.07 mm
  material:
    kn_over_r: 300 MPa
    ks_over_kn: 0.3
    friction: 17 deg
    rolling_stiffness: 0.7
    rolling_strength: 0.4
loading:
  control: cnl
  normal_stress: 50 kPa
  velocity: 20 mm/s
  displacement: 8 mm
output:
  history_every: 1000
  checkpoint_every: 50000
