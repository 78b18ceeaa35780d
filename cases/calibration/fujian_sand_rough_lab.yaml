# Lab-anchored calibration of the rough Fujian-sand interface: the same DEM tests as
# fujian_sand_rough.yaml (the same stored curves), but the friction level comes from the lab
# (docs/theory.md section 10: delta_cs 33.5 deg kept from the start model, delta_peak 37.9 deg as a lab
# target that fixes n_b) and the DEM curves inform only their shape: mobilisation (k_t, h_hat),
# softening (band thickness) and dilation (A_d, n_d). The reduced DEM box with the uncalibrated
# f_s = 4 micro-parameters is 4-5 deg stronger than the lab, so its levels cannot be used as such.
# Its particles are f_s = 4 times the sand's (d50 1.5 against 0.375 mm): DEM slips and dilations
# are divided by 4 before they meet the model (length_scale), so the fitted lengths (band
# thickness, mobilisation) are the sand's.
kind: calibration
name: fujian_sand_rough_dem_shape
title: Fujian sand on rough turned steel, DEM curve shapes with the lab friction
start_model: ../../models/interfaces/fujian_sand_rough.yaml
model_out: ../../models/interfaces/fujian_sand_rough_dem_shape.yaml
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
  length_scale: 4            # DEM d50 1.5 mm / sand d50 0.375 mm
tests:
  - {name: cnl_17, control: cnl, normal_stress: 17 kPa}
  - {name: cnl_34, control: cnl, normal_stress: 34 kPa}
  - {name: cnl_50, control: cnl, normal_stress: 50 kPa}
  - {name: cns_34, control: cns, normal_stress: 34 kPa, cns_stiffness: 50 kPa/mm}
fit:
  parameters:
    - {name: n_b, start: 2.0, min: 0.05, max: 15}
    - {name: k_t, start: 200 kPa/mm, min: 10 kPa/mm, max: 20000 kPa/mm}
    - {name: h_hat, start: 6, min: 0.2, max: 200}
    - {name: band_thickness, start: 3 mm, min: 0.3 mm, max: 20 mm}
    - {name: A_d, start: 1.0, min: 0.02, max: 10}
    - {name: n_d, start: 2.0, min: 0.05, max: 20}
  curves:
    shear_stress: {weight: 1.0, compare: shape}
    dilation: {weight: 0.5}
    normal_stress: {weight: 0.5}
  lab_targets:
    - {quantity: peak_friction_angle, normal_stress: 34 kPa, value: 37.9 deg, weight: 50, source: the thesis's laboratory data (docs/theory.md section 10)}
    - {quantity: critical_friction_angle, normal_stress: 34 kPa, value: 33.5 deg, weight: 50, source: the thesis's laboratory data (docs/theory.md section 10)}
  points: 60
  starts: 3
  max_iterations: 60
  model_step: 0.01 mm
