# Fujian sand on the rough turned-steel pipe, calibrated on the DEM curve shapes, the lab's
# friction angles and measured pull-outs (one parameter set must pass every
# validation of the interface model).
#
# Why: the sets fitted to the DEM alone (fujian_sand_rough.yaml, fujian_sand_rough_lab.yaml) miss
# the pull-out tests by 27-63 % (dem_reference/results/calibration_studies/README.md), because the reduced DEM box with the thesis's
# micro-parameters is stronger and more dilatant than the sand (its angles miss the lab's by more
# than 3 degrees). Here the DEM curves enter by their shape (compare: shape, lengths divided by f_s = 4),
# the lab angles fix the level (docs/theory.md section 10), and measured results of the thesis
# programme (docs/theory.md section 10) are targets in their own pipe-section pull-outs: Rough-17,
# -34 and -50 peaks, Rough-34's peak displacement ("near 5 mm") and Audibert-Nyman u_c, R-34-A20's
# T_u/T_1 and R-34-A2.5's T_p/T_1. Everything else the thesis programme checks is validation:
# the rough/smooth ratios, T_u/T_1 at 17 and 50 kPa and its pressure independence, most of the
# degradation within two cycles, T_p/T_1 after 5 and 10 mm cycles, softening, and aspi against
# the baselines (tests/app/thesis_programme_validate.cpp runs the whole programme with this set
# in place of fujian_sand_rough.yaml).
#
# Fitted: the monotonic constants and the cyclic structure's de_zeta, from the hand-calibrated
# set; A_z and c_zeta (how fast the cyclic memory builds) are kept, since with them free the fit
# met T_u/T_1 after 10 cycles by a slow build-up that left most of the drop after cycle 2. One
# start, about 30 s on the 12 stored DEM curves.
kind: calibration
name: fujian_sand_rough_programme
title: Fujian sand on rough turned steel, DEM curve shapes, lab friction and the measured pull-outs
start_model: ../../models/interfaces/fujian_sand_rough.yaml
model_out: ../../models/interfaces/fujian_sand_rough_programme.yaml
dem:
  specimen: {length: 17.01 mm, width: 12.76 mm, height: 10 mm, d_min: 1 mm, d_max: 2 mm, porosity: 0.40}
  soil:
    density: 2650 kg/m^3
    kn_over_r: 60 MPa
    ks_over_kn: 0.3
    friction: 22 deg
    rolling_stiffness: 0.8
    rolling_strength: 0.8
  surface:
    sphere_diameter: 4.5 mm
    roughness: 1.01
    material: {kn_over_r: 300 MPa, friction: 20 deg, rolling_stiffness: 0.7, rolling_strength: 0.8}
  loading: {velocity: 50 mm/s, displacement: 6 mm}
  seeds: [1, 2, 3]
  history_every: 500
  length_scale: 4
tests:
  - {name: cnl_17, control: cnl, normal_stress: 17 kPa}
  - {name: cnl_34, control: cnl, normal_stress: 34 kPa}
  - {name: cnl_50, control: cnl, normal_stress: 50 kPa}
  - {name: cns_34, control: cns, normal_stress: 34 kPa, cns_stiffness: 50 kPa/mm}
fit:
  parameters:
    - {name: n_b, start: 1.9183, min: 0.05, max: 15}
    - {name: h_hat, start: 6, min: 0.2, max: 200}
    - {name: band_thickness, start: 6.75 mm, min: 0.3 mm, max: 20 mm}
    - {name: A_d, start: 1.0, min: 0.02, max: 10}
    - {name: de_zeta, start: 0.18, min: 0.005, max: 0.5}
  curves:
    shear_stress: {weight: 1.0, compare: shape}
    dilation: {weight: 0.5}
    normal_stress: {weight: 0.5}
  lab_targets:
    - {quantity: peak_friction_angle, normal_stress: 34 kPa, value: 37.9 deg, weight: 50, source: the thesis's laboratory data (docs/theory.md section 10)}
    - {quantity: critical_friction_angle, normal_stress: 34 kPa, value: 33.5 deg, weight: 50, source: the thesis's laboratory data (docs/theory.md section 10)}
  pullout_targets:
    - {case: ../thesis/pullout_rough_17.yaml, quantity: peak_resistance, weight: 50}
    - {case: ../thesis/pullout_rough_34.yaml, quantity: peak_resistance, weight: 50}
    - {case: ../thesis/pullout_rough_50.yaml, quantity: peak_resistance, weight: 50}
    - {case: ../thesis/pullout_rough_34.yaml, quantity: critical_displacement, weight: 50}
    - {case: ../thesis/pullout_rough_34.yaml, quantity: peak_displacement, weight: 50}
    - {case: ../thesis/cyclic_R-34-A20.yaml, quantity: degradation_factor, weight: 50}
    - {case: ../thesis/cyclic_R-34-A2.5.yaml, quantity: post_cyclic_factor, weight: 50}
  points: 60
  starts: 1
  max_iterations: 30
  model_step: 0.01 mm
