# fujian_sand_rough_dem_labfirst.yaml, turned steel (rough): CNS interface model calibrated by `aspi calibrate` on DEM direct shear.
kind: interface
name: "Fujian sand on rough turned steel, fitted to the lab-first DEM box"
provenance: "Calibrated by aspi calibrate fujian_sand_rough_dem_labfirst.yaml on 2026-12-18T11:05:55Z with the DEM engine at commit 1df651e85b33 (dem_reference/, one thread, seeds 1 2 3). Start model: fujian_sand_rough.yaml. Fitted by GSL multifit_nlinear (trust region, 3 starts) on whole curves (shear stress, dilation, CNS normal stress) of the DEM tests: cnl_17 [weight 1, DEM c150ebf9e3057f33 7d245ac5cbbc36da 09a6f8bae59472e9; RMSE tau 0.703923 kPa, v 0.0279009 mm] cnl_34 [weight 1, DEM 1cb03c6aaceaf5b4 8acd438a2b9d56f9 82e3701e77f6426a; RMSE tau 1.29741 kPa, v 0.0358742 mm] cnl_50 [weight 1, DEM 065f93ed970d8c36 1b73a9e0d010e55f c8cf92fb933e6650; RMSE tau 1.70175 kPa, v 0.0497289 mm] cns_34 [weight 1, DEM 43238d6dccfad9cc 4d9cb74cdbd09371 752ff1f237deccc2; RMSE tau 2.36013 kPa, v 0.0244743 mm, sigma_n 2.83535 kPa]. Lab targets: none. Fitted: delta_cs 28.7821 +- 0.489374 deg; n_b 2.7186 +- 0.131687 ; k_t 19949.7 +- inf kPa/mm; h_hat 12.3281 +- 0.566045 ; band_thickness 9.05206 +- 0.264493 mm; A_d 0.402115 +- 0.0374354 ; n_d 1.45138 +- 0.258455 ; not constrained by the data: k_t: pinned at its upper bound; Other constants are the start model's. Report: calibration.md of the run."
soil: ../soils/fujian_sand_dense.yaml
surface:
  name: "turned steel (rough)"
  R_max: 0.38 mm
  hardness_HRA: 59
  source: start model
friction:
  delta_peak: 39.3684 deg
  delta_cs: 28.7821 deg
  source: delta_cs fitted or from the start model; delta_peak the model's CNL peak at 34 kPa
cns_model:
  k_t: 19949.7 kPa/mm
  k_n: 400 kPa/mm
  n_e: 1
  h_hat: 12.3281
  A_d: 0.402115
  n_d: 1.45138
  n_b: 2.7186
  c_alpha: 500 1/m
  A_z: 0.3
  c_zeta: 20000 1/m
  de_zeta: 0.18
  psi_formed: 0.05
  band_thickness_d50: {smooth: 24.1388, rough: 24.1388}   # t_s of this model (fitted, or the start model's)
  unloading_ratio: 2.5
