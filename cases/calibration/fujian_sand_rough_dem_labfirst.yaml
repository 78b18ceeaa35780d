# Lab-first DEM box (micro-parameters set on the lab angles first): the rough calibration matrix of
# fujian_sand_rough.yaml in a DEM set towards the lab interface angles (its full boxes at rolling
# strength 0.5: rough 39.7 / 30.8 deg to 8 mm against 37.9 / 33.5, smooth 19.9 / 18.4 against
# 18.4 / 17.3, both within 3 deg; at 0.4 the rough critical state was 4.4 deg low):
# 6 x 6 surface-sphere spacings (25.5 x 25.5 mm; a 17 x 12.8 mm box softens to 27 deg at 17 kPa
# and scatters by 8 deg between seeds), 20 mm high (a 10 mm box is about 4 degrees too strong),
# the thesis' ridged pipe clump (rows 1.07 mm apart across the shear direction), radius-expansion
# target 0.396 (I_D 85 %), rolling strength 0.5 for soil and pipe and pipe friction 17 deg instead
# of the thesis's 0.8 and 20 deg (see dem_reference/results/strength_study/README.md: with
# those the boxes are 3-5 degrees too strong, and the smooth lab angle lies below a 20 deg micro
# friction). 10 mm of travel: at 6 mm the box is still softening (its last fifth 35 deg at 34 kPa
# against 30 deg at 8-10 mm, where the full box also levels off). k_n is fitted: the CNS test's
# dilation (1.0 mm against the CNL tests' 1.1) fixes the band's normal stiffness (with the stock
# 400 kPa/mm the model's CNS dilation stopped at 0.66 mm).
kind: calibration
name: fujian_sand_rough_dem_labfirst
title: Fujian sand on rough turned steel, fitted to the lab-first DEM box
start_model: ../../models/interfaces/fujian_sand_rough.yaml
model_out: ../../models/interfaces/fujian_sand_rough_dem_labfirst.yaml
dem:
  specimen: {length: 25.515 mm, width: 25.52 mm, height: 20 mm, d_min: 1 mm, d_max: 2 mm, porosity: 0.396}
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
  loading: {velocity: 50 mm/s, displacement: 10 mm}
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
