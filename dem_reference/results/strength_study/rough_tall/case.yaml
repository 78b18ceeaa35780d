# Issue 4 strength study: medium rough-interface box (30 x 30 x 10 mm), Table 7.2 micro-parameters.
# Variants are made from this file by dem_reference/scripts/strength-study (see
# dem_reference/results/strength_study/README.md for the table of results).
kind: direct_shear
title: issue 4 study, medium rough interface (R_n 1.01), CNL 50 kPa
seed: 1
threads: 1
specimen:
  length: 30 mm
  width: 30 mm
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
  displacement: 3 mm
output:
  history_every: 500
  checkpoint_every: 50000
