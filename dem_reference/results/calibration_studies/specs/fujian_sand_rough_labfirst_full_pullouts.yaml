# Fujian sand on the rough turned-steel pipe: the full-size lab-first DEM-only set
# (fujian_sand_rough_dem_labfirst_full.yaml, this spec's start model, fitted to the same DEM
# curves) with its cyclic memory fitted to two measured cyclic pull-outs, as
# fujian_sand_rough_labfirst_pullouts.yaml does for the 25.5 mm box (one parameter set
# must reproduce the DEM and pass every validation of the interface model). de_zeta and
# psi_formed act only after a reversal, so the DEM curves stay those of the DEM-only set and the
# monotonic pull-outs stay its predictions; the fit targets R-34-A20's T_u/T_1 and R-34-A2.5's
# T_p/T_1 (docs/theory.md section 10), and every other check of the thesis programme validates it.
# Four starts: from the first (de_zeta 0.18, psi_formed 0.05) the fit ends at psi_formed's upper
# bound; a later one finds de_zeta 0.133, psi_formed 0.016 (about 60 s in all).
# Result (models/README.md): every check of the thesis programme passes but the rough/smooth peak
# ratio (3.16-3.22 against at most 3.1, with the stock smooth model), so it is stored as data, not
# used by the thesis cases.
kind: calibration
name: fujian_sand_rough_labfirst_full_pullouts
title: Fujian sand on rough turned steel, full-size lab-first DEM curves and two cyclic pull-out factors
start_model: ../../../../models/interfaces/fujian_sand_rough_dem_labfirst_full.yaml
model_out: ../interfaces/fujian_sand_rough_labfirst_full_pullouts.yaml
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
  starts: 4
  max_iterations: 30
  model_step: 0.01 mm
