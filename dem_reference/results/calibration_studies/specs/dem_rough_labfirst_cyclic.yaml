# Two-way CNS cycles in the lab-first DEM box (monotonic and cyclic tests in one
# matrix): the box, DEM and monotonic tests of fujian_sand_rough_dem_labfirst.yaml (seeds 1 and 2;
# its fitted model is the start here) and two cyclic tests at CNS 34 kPa, 50 kPa/mm: 4 two-way
# cycles of 2.5 mm (40 mm of travel, R-34-A2.5's amplitude) and 3 of 10 mm (120 mm, R-34-A10's).
# Only the cyclic constants are fitted (they do not act on a monotonic curve, so the monotonic
# constants stay the DEM-only set's); the cyclic pull-outs of the thesis programme are then
# predictions (models/README.md: the DEM interface keeps most of its strength, T/T_1 about 0.78
# after 10 mm cycles, and the set predicts T_u/T_1 0.63 for the rough pipe, measured 0.32).
kind: calibration
name: dem_rough_labfirst_cyclic
title: Lab-first DEM box, monotonic and two-way CNS cycles of 2.5 and 10 mm
start_model: ../../../../models/interfaces/fujian_sand_rough_dem_labfirst.yaml
model_out: ../interfaces/fujian_sand_rough_dem_labfirst_cyclic.yaml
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
  seeds: [1, 2]
  history_every: 500
tests:
  - {name: cnl_17, control: cnl, normal_stress: 17 kPa}
  - {name: cnl_34, control: cnl, normal_stress: 34 kPa}
  - {name: cnl_50, control: cnl, normal_stress: 50 kPa}
  - {name: cns_34, control: cns, normal_stress: 34 kPa, cns_stiffness: 50 kPa/mm}
  - {name: cns_34_cyc, control: cns, normal_stress: 34 kPa, cns_stiffness: 50 kPa/mm, cycles: 4, amplitude: 2.5 mm}
  - {name: cns_34_cyc10, control: cns, normal_stress: 34 kPa, cns_stiffness: 50 kPa/mm, cycles: 3, amplitude: 10 mm}
fit:
  parameters:
    - {name: c_alpha, start: 500 1/m, min: 10 1/m, max: 100000 1/m}
    - {name: A_z, start: 0.3, min: 0.01, max: 3}
    - {name: c_zeta, start: 20000 1/m, min: 100 1/m, max: 1000000 1/m}
    - {name: de_zeta, start: 0.18, min: 0.005, max: 0.5}
    - {name: psi_formed, start: 0.05, min: 0.001, max: 0.5}
  curves:
    shear_stress: {weight: 1.0}
    dilation: {weight: 0.5}
    normal_stress: {weight: 0.5}
  points: 100
  starts: 3
  max_iterations: 60
  model_step: 0.01 mm
