# The smooth lab-first DEM box at the pull-out's own confinement (CNS at 4G/D of each thesis case): the DEM
# block and matrix of fujian_sand_smooth_dem_labfirst.yaml (whose stored tests this spec reuses)
# plus three CNS tests at the initial mean contact pressure and cavity stiffness 4G/D of aspi's
# pull-out section for Smooth-17/34/50 (11.58 / 23.16 / 34.06 kPa, 14.88 / 29.77 / 43.77 kPa/mm:
# the soil, K0 and G of the rough cases). pi D times such a test's shear stress is the DEM's own,
# model-free estimate of a uniform section's pull-out resistance; with the rough box's
# (fujian_sand_rough_dem_labfirst_full_pipecns.yaml) it gives the DEM's rough/smooth ratio.
# 70-90 s per pipe test on one core. Result (dem_reference/results/calibration_studies/README.md): 1.51 / 2.86 / 4.16 kN/m, 16-26 %
# below the measured smooth band, and a DEM rough/smooth ratio of 4.0-4.2 (measured 2.70-2.85).
kind: calibration
name: fujian_sand_smooth_dem_labfirst_pipecns
title: Fujian sand on smooth steel, fitted to the lab-first DEM box with CNS at the pull-out confinement
start_model: ../../models/interfaces/fujian_sand_smooth.yaml
model_out: ../../models/interfaces/fujian_sand_smooth_dem_labfirst_pipecns.yaml
dem:
  specimen: {length: 20.69 mm, width: 20.0 mm, height: 20 mm, d_min: 1 mm, d_max: 2 mm, porosity: 0.396}
  soil:                      # docs/theory.md section 8, soil column, with the lab-first rolling strength
    density: 2650 kg/m^3
    kn_over_r: 60 MPa
    ks_over_kn: 0.3
    friction: 22 deg
    rolling_stiffness: 0.8
    rolling_strength: 0.5
  surface:
    sphere_diameter: 4.5 mm
    roughness: 0.04          # R_n of the smooth pipe (docs/theory.md section 10)
    across_spacing: 1.07 mm  # the thesis' 1.2 degree circumferential rows
    material: {kn_over_r: 300 MPa, friction: 17 deg, rolling_stiffness: 0.7, rolling_strength: 0.5}
  loading: {velocity: 50 mm/s, displacement: 6 mm}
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
    - {name: delta_cs, start: 20 deg, min: 10 deg, max: 40 deg}
    - {name: c_int, start: 0.5 kPa, min: 0 kPa, max: 10 kPa}
    - {name: n_b, start: 1.0, min: 0.05, max: 15}
    - {name: h_hat, start: 6, min: 0.2, max: 200}
    - {name: band_thickness, start: 3 mm, min: 0.3 mm, max: 40 mm}
    - {name: A_d, start: 0.5, min: 0.01, max: 10}
    - {name: n_d, start: 2.0, min: 0.05, max: 20}
    - {name: k_t, start: 200 kPa/mm, min: 10 kPa/mm, max: 20000 kPa/mm}
    - {name: k_n, start: 400 kPa/mm, min: 20 kPa/mm, max: 20000 kPa/mm}
  curves:
    shear_stress: {weight: 1.0}
    dilation: {weight: 0.5}
    normal_stress: {weight: 0.5}
  points: 60
  starts: 3
  max_iterations: 100
  model_step: 0.01 mm
