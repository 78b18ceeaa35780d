# Calibrated smooth-interface direct shear (docs/theory.md section 8, f_s = 4): 60 mm long, 20 mm high,
# periodic width 20 mm (13 d50; a smooth interface needs 5.7 d50 for its critical state).
kind: direct_shear
title: calibrated 60 x 20 x 20 mm smooth interface (R_n 0.04), CNL 50 kPa
seed: 1
threads: 1
specimen:
  length: 60 mm
  width: 20 mm
  height: 20 mm
  d_min: 1 mm
  d_max: 2 mm
  # I_D 85 % (the thesis) on the thesis' simulated porosity range 0.373-0.499 (by void ratio:
  # e = 0.996 - 0.85 (0.996 - 0.595) = 0.655); the radius-expansion target (0.38 before the strength study).
  porosity: 0.396
soil:
  density: 2650 kg/m^3
  kn_over_r: 60 MPa
  ks_over_kn: 0.3
  friction: 22 deg
  rolling_stiffness: 0.8
  rolling_strength: 0.8
interface:
  sphere_diameter: 4.5 mm
  roughness: 0.04
  # The thesis' pipe clump: 1.2 degree circumferential spacing (51 mm x 0.0209 = 1.07 mm) across
  # the shear direction (before the strength study the axial 1.03 mm was used both ways).
  across_spacing: 1.07 mm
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
  displacement: 3 mm
output:
  history_every: 1000
  checkpoint_every: 50000
