# Full-size soft-rolling DEM box (a quarter of the rolling stiffness): the matrix of
# fujian_sand_rough_dem_labfirst_full.yaml (60 x 60 x 20 mm, 20 mm/s, 8 mm, seeds 1 and 2) with
# the thesis's rolling strength 0.8 and a rolling stiffness of 0.2 for soil and pipe, about a
# quarter of the thesis's 0.8 / 0.7 (between equal spheres, the stiffness on PFC's effective
# radius; the strength stays YADE's: a calibration to the lab, not a reading of the thesis). In
# the 30 x 30 x 20 mm strength-study box (dem_reference/results/strength_study) the
# lab-first micro-parameters (rolling strength 0.5, stiffness 0.8 / 0.7) peak at 39.2 deg and end
# at 31.7 deg at 8 mm; these at 37.9 and 32.6 (lab 37.9 / 33.5): the softer rolling takes 1.3 deg
# off the peak and puts 0.9 deg on the critical state.
# In this full box most of that was the seed: CNL 50 kPa peaks at 39.4 / 40.1 deg and ends at
# 31.8 / 32.0 (seeds 1 / 2; lab-first 39.7 / 40.7 and 30.8 / 32.0), and it dilates and resists
# CNS more. Each test costs 15-20 min on one core. Result (dem_reference/results/calibration_studies/README.md): the DEM curves within
# 10 % (CNS peak -6.4 %), and the Rough-17/34/50 pull-outs +2.5 / +19.6 / +17.6 % from the
# measurements: stronger than the lab-first box's, so stored as data.
kind: calibration
name: fujian_sand_rough_dem_softroll_full
title: Fujian sand on rough turned steel, fitted to the full-size soft-rolling DEM box
start_model: ../../models/interfaces/fujian_sand_rough.yaml
model_out: ../../models/interfaces/fujian_sand_rough_dem_softroll_full.yaml
dem:
  specimen: {length: 60 mm, width: 60 mm, height: 20 mm, d_min: 1 mm, d_max: 2 mm, porosity: 0.396}
  soil:                      # docs/theory.md section 8, soil column
    density: 2650 kg/m^3
    kn_over_r: 60 MPa
    ks_over_kn: 0.3
    friction: 22 deg
    rolling_stiffness: 0.2   # docs/theory.md.8 (see the header)
    rolling_strength: 0.8
  surface:
    sphere_diameter: 4.5 mm  # 3 d50 of the f_s = 4 particles
    roughness: 1.01          # R_n of the rough pipe (docs/theory.md section 10)
    across_spacing: 1.07 mm  # the thesis' 1.2 degree circumferential rows
    material: {kn_over_r: 300 MPa, friction: 17 deg, rolling_stiffness: 0.2, rolling_strength: 0.8}
  loading: {velocity: 20 mm/s, displacement: 8 mm}
  seeds: [1, 2]
  history_every: 500
tests:
  - {name: cnl_17, control: cnl, normal_stress: 17 kPa}
  - {name: cnl_34, control: cnl, normal_stress: 34 kPa}
  - {name: cnl_50, control: cnl, normal_stress: 50 kPa}
  - {name: cns_34, control: cns, normal_stress: 34 kPa, cns_stiffness: 50 kPa/mm}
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
