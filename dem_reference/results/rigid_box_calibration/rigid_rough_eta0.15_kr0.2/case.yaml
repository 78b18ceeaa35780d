# Rigid against periodic calibration box (thesis Chapter 7: periodic sides 17.9 % weaker at 34 kPa,
# displacement to peak 126.9 % larger): shear_rough_labfirst.yaml at 34 kPa to 3 mm, rigid sides.
kind: direct_shear
title: lab-first rough interface (R_n 1.01), rigid box 60 x 60 x 20 mm, CNL 34 kPa, 3 mm
seed: 1
threads: 1
specimen:
  length: 60 mm
  width: 60 mm
  height: 20 mm
  d_min: 1 mm
  d_max: 2 mm
  # I_D 85 % (the thesis) on the thesis' simulated porosity range 0.373-0.499 (by void ratio:
  # e = 0.996 - 0.85 (0.996 - 0.595) = 0.655); the radius-expansion target (0.38 before the strength study).
  porosity: 0.396
  boundary: rigid
soil:
  density: 2650 kg/m^3
  kn_over_r: 60 MPa
  ks_over_kn: 0.3
  friction: 22 deg
  rolling_stiffness: 0.2
  rolling_strength: 0.15
interface:
  sphere_diameter: 4.5 mm
  roughness: 1.01
  # The thesis' pipe clump: 1.2 degree circumferential spacing (51 mm x 0.0209 = 1.07 mm), i.e.
  # rows across the shear direction (a square grid before the strength study).
  across_spacing: 1.07 mm
  material:
    kn_over_r: 300 MPa
    ks_over_kn: 0.3
    friction: 17 deg
    rolling_stiffness: 0.2
    rolling_strength: 0.15
loading:
  control: cnl
  normal_stress: 34 kPa
  velocity: 20 mm/s
  displacement: 5 mm
output:
  history_every: 1000
  checkpoint_every: 50000
