# fujian_sand_rough_dem_labfirst_full.yaml, turned steel (rough): CNS interface model calibrated by `aspi calibrate` on DEM direct shear.
kind: interface
name: "Fujian sand on rough turned steel, fitted to the full-size lab-first DEM box"
provenance: "Calibrated by aspi calibrate fujian_sand_rough_dem_labfirst_full.yaml on 2026-12-18T16:27:48Z with the DEM engine at commit 54c1c1db950c (dem_reference/, one thread, seeds 1). Start model: fujian_sand_rough.yaml. Fitted by GSL multifit_nlinear (trust region, 3 starts) on whole curves (shear stress, dilation, CNS normal stress) of the DEM tests: cnl_17 [weight 1, DEM 078a4dd8b6eb1694; RMSE tau 0.754133 kPa, v 0.0268447 mm] cnl_34 [weight 1, DEM f6afc40407b4248b; RMSE tau 1.369 kPa, v 0.0310246 mm] cnl_50 [weight 1, DEM 997baffcedba16ad; RMSE tau 1.75315 kPa, v 0.0282628 mm] cns_34 [weight 1, DEM 37edd654b14148a3; RMSE tau 2.76601 kPa, v 0.0259491 mm, sigma_n 1.21532 kPa]. Lab targets: none. Fitted: delta_cs 30.0406 +- 0.23203 deg; n_b 2.61205 +- 0.0716445 ; k_t 19926.4 +- inf kPa/mm; k_n 833.234 +- 60.5703 kPa/mm; h_hat 15.8351 +- 0.482176 ; band_thickness 9.8114 +- 0.128536 mm; A_d 0.476016 +- 0.0355748 ; n_d 1.0545 +- 0.244713 ; not constrained by the data: k_t: pinned at its upper bound; Other constants are the start model's. Report: calibration.md of the run."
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
  de_zeta: 0.18
  psi_formed: 0.05
  band_thickness_d50: {smooth: 26.1637, rough: 26.1637}   # t_s of this model (fitted, or the start model's)
  unloading_ratio: 2.5
