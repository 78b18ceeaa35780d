# The full-size lab-first DEM box at the pull-out's own confinement (CNS at 4G/D of each thesis case): the
# DEM block and matrix of fujian_sand_rough_dem_labfirst_full.yaml (whose stored tests this spec
# reuses) plus three CNS tests at the initial mean contact pressure and cavity stiffness 4G/D
# that aspi's pull-out section gives Rough-17/34/50 with that model (summary.json of the thesis
# cases: 11.58 / 23.16 / 34.06 kPa, 14.88 / 29.77 / 43.77 kPa/mm). pi D times such a test's
# shear stress is the DEM's own, model-free estimate of a uniform section's pull-out resistance.
# Each pipe test costs about 34 min on one core. Result (dem_reference/results/calibration_studies/README.md): the DEM puts Rough-17/34/50
# at 5.98 / 11.87 / 16.76 kN/m (+6 / +25 / +20 % from the measurements); the fitted set meets every
# DEM curve within 10 % and pulls out at -1.5 / +15.1 / +13.2 %: stored as data.
kind: calibration
name: fujian_sand_rough_dem_labfirst_full_pipecns
title: Fujian sand on rough turned steel, fitted to the full-size lab-first DEM box with CNS at the pull-out confinement
start_model: ../../models/interfaces/fujian_sand_rough.yaml
model_out: ../../models/interfaces/fujian_sand_rough_dem_labfirst_full_pipecns.yaml
dem:
  specimen: {length: 60 mm, width: 60 mm, height: 20 mm, d_min: 1 mm, d_max: 2 mm, porosity: 0.396}
  soil:                      # docs/theory.md section 8, soil column
    density: 2650 kg/m^3
    kn_over_r: 60 MPa
    ks_over_kn: 0.3
    friction: 22 deg
    rolling_stiffness: 0.8
    rolling_strength: 0.5
  surface:
    sphere_diameter: 4.5 mm  # 3 d50 of the f_s = 4 particles
    roughness: 1.01          # R_n of the rough pipe (docs/theory.md section 10)
    across_spacing: 1.07 mm  # the thesis' 1.2 degree circumferential rows
    material: {kn_over_r: 300 MPa, friction: 17 deg, rolling_stiffness: 0.7, rolling_strength: 0.5}
  loading: {velocity: 20 mm/s, displacement: 8 mm}
  seeds: [1, 2]
  history_every: 500
tests:
  - {name: cnl_17, control: cnl, normal_stress: 17 kPa}
  - {name: cnl_34, control: cnl, normal_stress: 34 kPa}
  - {name: cnl_50, control: cnl, normal_stress: 50 kPa}
  - {name: cns_34, control: cns, normal_stress: 34 kPa, cns_stiffness: 50 kPa/mm}
  - {name: pipe_17, control: cns, normal_stress: 11.6 kPa, cns_stiffness: 14.9 kPa/mm}
  - {name: pipe_34, control: cns, normal_stress: 23.2 kPa, cns_stiffness: 29.8 kPa/mm}
  - {name: pipe_50, control: cns, normal_stress: 34.1 kPa, cns_stiffness: 43.8 kPa/mm}
fit:
  parameters:
    - {name: delta_cs, start: 33.5 deg, min: 20 deg, max: 50 deg}
    - {name: n_b, start: 2.0, min: 0.05, max: 15}
    - {name: k_t, start: 200 kPa/mm, min: 10 kPa/mm, max: 20000 kPa/mm}
    - {name: k_n, start: 400 kPa/mm, min: 20 kPa/mm, max: 20000 kPa/mm}
    - {name: h_hat, start: 6, min: 0.2, max: 200}
    - {name: band_thickness, start: 6.75 mm, min: 1 mm, max: 40 mm}
    - {name: A_d, start: 1.0, min: 0.02, max: 10}
    - {name: n_d, start: 2.0, min: 0.05, max: 20}
  curves:
    shear_stress: {weight: 1.0}
    dilation: {weight: 0.5}
    normal_stress: {weight: 0.5}
  points: 60
  starts: 3
  max_iterations: 60
  model_step: 0.01 mm
