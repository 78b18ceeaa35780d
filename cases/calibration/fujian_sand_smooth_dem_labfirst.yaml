# Calibration of the smooth Fujian-sand interface (R_n 0.04, docs/theory.md section 10) on the lab-first
# DEM (rolling strength 0.5 for soil and pipe, pipe friction 17 deg, the thesis' ridged pipe clump,
# porosity target 0.396: the micro-parameters whose full-size boxes reproduce the lab angles within
# 3 deg, smooth 19.9 / 18.4 against 18.4 / 17.3; dem_reference/results/shear_smooth_labfirst), as
# fujian_sand_rough_dem_labfirst.yaml does for the rough surface, so that both surfaces of the
# thesis programme come from one DEM. Box 20.69 x 20 x 20 mm (20 x 19 surface-sphere spacings of
# the smooth clump; 20 mm high as the rough box), 2,475 particles; CNL at 17, 34, 50 kPa and
# CNS at 34 kPa (50 kPa/mm), 6 mm, two seeds. All model constants the DEM curves inform are fitted,
# at the DEM's own scale, with no lab or pull-out target.
kind: calibration
name: fujian_sand_smooth_dem_labfirst
title: Fujian sand on smooth steel, fitted to the lab-first DEM box
start_model: ../../models/interfaces/fujian_sand_smooth.yaml
model_out: ../../models/interfaces/fujian_sand_smooth_dem_labfirst.yaml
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
