# fujian_sand_rough_softroll_full_pullouts.yaml, turned steel (rough): CNS interface model calibrated by `aspi calibrate` on DEM direct shear.
kind: interface
name: "Fujian sand on rough turned steel, full-size soft-rolling DEM curves and two cyclic pull-out factors"
provenance: "Calibrated by aspi calibrate fujian_sand_rough_softroll_full_pullouts.yaml on 2026-12-18T20:03:44Z with the DEM engine at commit 439ffc5f2cbd (dem_reference/, one thread, seeds 1 2). Start model: fujian_sand_rough_dem_softroll_full.yaml. Fitted by GSL multifit_nlinear (trust region, 4 starts) on whole curves (shear stress, dilation, CNS normal stress) of the DEM tests: cnl_17 [weight 1, DEM c5ca5b65beb0642d f5d95ddc6ceba838; RMSE tau 0.854574 kPa, v 0.0280815 mm] cnl_34 [weight 1, DEM 146c3a66caebc96a d6ecb784e3965f83; RMSE tau 1.18822 kPa, v 0.0209725 mm] cnl_50 [weight 1, DEM 49a951db1256a724 86270cfb6c2980e9; RMSE tau 1.92982 kPa, v 0.031536 mm] cns_34 [weight 1, DEM 89c753acca83e3b0 19322bc31ba7ebe5; RMSE tau 2.33482 kPa, v 0.0149311 mm, sigma_n 0.85327 kPa]. Lab targets: none. Pull-out targets: cyclic_R-34-A20.yaml degradation_factor 0.32 (weight 20, fitted 0.32) cyclic_R-34-A2.5.yaml post_cyclic_factor 1.2 (weight 20, fitted 1.1361). Fitted: de_zeta 0.124614 +- 0.000190053 ; psi_formed 0.01635 +- inf ; not constrained by the data: psi_formed: no effect on the residuals at the optimum (a direction of singular value 0); held at its fitted value for the others' standard deviations; Other constants are the start model's. Report: calibration.md of the run."
soil: ../../../../models/soils/fujian_sand_dense.yaml
surface:
  name: "turned steel (rough)"
  R_max: 0.38 mm
  hardness_HRA: 59
  source: start model
friction:
  delta_peak: 41.0665 deg
  delta_cs: 30.3912 deg
  source: delta_cs fitted or from the start model; delta_peak the model's CNL peak at 34 kPa
cns_model:
  k_t: 19910.4 kPa/mm
  k_n: 668.886 kPa/mm
  n_e: 1
  h_hat: 14.0929
  A_d: 0.324658
  n_d: 3.14272
  n_b: 2.71749
  c_alpha: 500 1/m
  A_z: 0.3
  c_zeta: 20000 1/m
  de_zeta: 0.124614
  psi_formed: 0.01635
  band_thickness_d50: {smooth: 29.7887, rough: 29.7887}   # t_s of this model (fitted, or the start model's)
  unloading_ratio: 2.5
