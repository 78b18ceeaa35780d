# Lab-first smooth interface direct shear (60 x 20 x 20 mm, f_s = 4): shear_smooth_calibrated.yaml
# with rolling strength 0.5 (soil and pipe) and pipe friction 17 deg instead of the thesis's 0.8
# and 20 deg, the set that reproduces the lab angles (the DEM strength study).
kind: direct_shear
title: lab-first 60 x 20 x 20 mm smooth interface (R_n 0.04), rolling strength 0.5, CNL 50 kPa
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
  rolling_strength: 0.5
interface:
  sphere_diameter: 4.5 mm
  roughness: 0.04
  # The thesis' pipe clump: 1.2 degree circumferential spacing (51 mm x 0.0209 = 1.07 mm) across
  # the shear direction (before the strength study the axial 1.03 mm was used both ways).
  across_spacing: 1.07 mm
  material:
    kn_over_r: 300 MPa
    ks_over_kn: 0.3
    friction: 17 deg
    rolling_stiffness: 0.7
    rolling_strength: 0.5
loading:
  control: cnl
  normal_stress: 50 kPa
  velocity: 20 mm/s
  displacement: 3 mm
output:
  history_every: 1000
  checkpoint_every: 50000
