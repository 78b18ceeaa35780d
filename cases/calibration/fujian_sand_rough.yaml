# Calibration of the rough Fujian-sand interface (turned steel, R_n 1.01) on reduced DEM direct
# shear: CNL at 17, 34, 50 kPa and one CNS test at 34 kPa, three seeds each, in a periodic box of
# 4 x 3 surface-sphere spacings (17 x 12.8 x 10 mm, about 725 particles of 1-2 mm: f_s = 4 of
# docs/theory.md section 8). All model constants the DEM curves inform are fitted, the friction too
# (delta_cs, n_b): this is the model of the virtual laboratory, not the lab-anchored one.
kind: calibration
name: fujian_sand_rough_dem
title: Fujian sand on rough turned steel, fitted to reduced DEM direct shear
start_model: ../../models/interfaces/fujian_sand_rough.yaml
model_out: ../../models/interfaces/fujian_sand_rough_dem.yaml
dem:
  specimen: {length: 17.01 mm, width: 12.76 mm, height: 10 mm, d_min: 1 mm, d_max: 2 mm, porosity: 0.40}
  soil:                      # docs/theory.md section 8, soil column
    density: 2650 kg/m^3
    kn_over_r: 60 MPa
    ks_over_kn: 0.3
    friction: 22 deg
    rolling_stiffness: 0.8
    rolling_strength: 0.8
  surface:
    sphere_diameter: 4.5 mm  # 3 d50 of the f_s = 4 particles
    roughness: 1.01          # R_n of the rough pipe (docs/theory.md section 10)
    material: {kn_over_r: 300 MPa, friction: 20 deg, rolling_stiffness: 0.7, rolling_strength: 0.8}
  loading: {velocity: 50 mm/s, displacement: 6 mm}
  seeds: [1, 2, 3]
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
