# Fujian sand on the rough turned-steel pipe: the lab-first DEM-only set
# (fujian_sand_rough_dem_labfirst.yaml, this spec's start model, fitted to the same DEM curves) with
# its cyclic memory fitted to two measured cyclic pull-outs (one parameter
# set must reproduce the DEM and pass every validation of the interface model).
#
# Why: the DEM-only set reproduces the DEM curves and predicts the monotonic pull-outs, but its
# cyclic constants are the hand-calibrated set's and its cyclic factors miss (T_u/T_1 0.15,
# T_p/T_1 0.23). The lab-first box has no cyclic DEM test that reaches the pull-out's 20 mm
# amplitude, so here only the cyclic memory's de_zeta and psi_formed are fitted, to R-34-A20's
# T_u/T_1 and R-34-A2.5's T_p/T_1 (docs/theory.md section 10). They do not act on a monotonic curve, so
# the DEM curves stay those of the DEM-only set and the monotonic pull-outs stay its predictions.
# Result (models/README.md): every cyclic check of the thesis programme passes, the Rough-34 peak
# (+15.5 %) and the rough/smooth ratios (3.24-3.30 with the stock smooth model) do not, so it is
# data for the next fit, not a validated set. Fitting the monotonic constants too, with the lab
# peak angle as a target, moves the DEM curves out of their 10 % (CNS peak -11.7 %).
kind: calibration
name: fujian_sand_rough_labfirst_pullouts
title: Fujian sand on rough turned steel, lab-first DEM curves and two cyclic pull-out factors
start_model: ../../../../models/interfaces/fujian_sand_rough_dem_labfirst.yaml
model_out: ../interfaces/fujian_sand_rough_labfirst_pullouts.yaml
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
    - {name: de_zeta, start: 0.18, min: 0.005, max: 0.5}
    - {name: psi_formed, start: 0.05, min: 0.001, max: 0.5}
  curves:
    shear_stress: {weight: 1.0}
    dilation: {weight: 0.5}
    normal_stress: {weight: 0.5}
  pullout_targets:
    - {case: ../../../../cases/thesis/cyclic_R-34-A20.yaml, quantity: degradation_factor, weight: 20}
    - {case: ../../../../cases/thesis/cyclic_R-34-A2.5.yaml, quantity: post_cyclic_factor, weight: 20}
  points: 60
  starts: 1
  max_iterations: 30
  model_step: 0.01 mm
