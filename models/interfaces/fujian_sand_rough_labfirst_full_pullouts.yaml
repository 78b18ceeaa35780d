# fujian_sand_rough_labfirst_full_pullouts.yaml, turned steel (rough): CNS interface model calibrated by `aspi calibrate` on DEM direct shear.
kind: interface
name: "Fujian sand on rough turned steel, full-size lab-first DEM curves and two cyclic pull-out factors"
provenance: "Calibrated by aspi calibrate fujian_sand_rough_labfirst_full_pullouts.yaml on 2026-12-18T16:44:32Z with the DEM engine at commit 7bf7f64694bc (dem_reference/, one thread, seeds 1). Start model: fujian_sand_rough_dem_labfirst_full.yaml. Fitted by GSL multifit_nlinear (trust region, 4 starts) on whole curves (shear stress, dilation, CNS normal stress) of the DEM tests: cnl_17 [weight 1, DEM 078a4dd8b6eb1694; RMSE tau 0.754133 kPa, v 0.0268454 mm] cnl_34 [weight 1, DEM f6afc40407b4248b; RMSE tau 1.369 kPa, v 0.0310247 mm] cnl_50 [weight 1, DEM 997baffcedba16ad; RMSE tau 1.75315 kPa, v 0.0282622 mm] cns_34 [weight 1, DEM 37edd654b14148a3; RMSE tau 2.76601 kPa, v 0.0259488 mm, sigma_n 1.21533 kPa]. Lab targets: none. Pull-out targets: cyclic_R-34-A20.yaml degradation_factor 0.32 (weight 20, fitted 0.32) cyclic_R-34-A2.5.yaml post_cyclic_factor 1.2 (weight 20, fitted 1.06764). Fitted: de_zeta 0.137295 +- 0.00040672 ; psi_formed 0.00862145 +- inf ; not constrained by the data: psi_formed: no effect on the residuals at the optimum (a direction of singular value 0); held at its fitted value for the others' standard deviations; Other constants are the start model's. Report: calibration.md of the run."
soil: ../soils/fujian_sand_dense.yaml
surface:
  name: "turned steel (rough)"
  R_max: 0.38 mm
  hardness_HRA: 59
  source: start model
friction:
  delta_peak: 40.849 deg
  delta_cs: 30.0406 deg
  source: delta_cs fitted or from the start model; delta_peak the model's CNL peak at 34 kPa
cns_model:
  k_t: 19926.4 kPa/mm
  k_n: 833.234 kPa/mm
  n_e: 1
  h_hat: 15.8351
  A_d: 0.476016
  n_d: 1.0545
  n_b: 2.61205
  c_alpha: 500 1/m
  A_z: 0.3
  c_zeta: 20000 1/m
  de_zeta: 0.137295
  psi_formed: 0.00862145
  band_thickness_d50: {smooth: 26.1637, rough: 26.1637}   # t_s of this model (fitted, or the start model's)
  unloading_ratio: 2.5
