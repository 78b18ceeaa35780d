# fujian_sand_rough_labfirst_full_pullouts.yaml, turned steel (rough): CNS interface model calibrated by `aspi calibrate` on DEM direct shear.
kind: interface
name: "Fujian sand on rough turned steel, full-size lab-first DEM curves and two cyclic pull-out factors"
provenance: "Calibrated by aspi calibrate fujian_sand_rough_labfirst_full_pullouts.yaml on 2026-12-18T18:09:55Z with the DEM engine at commit c15cdda97fb1 (dem_reference/, one thread, seeds 1 2). Start model: fujian_sand_rough_dem_labfirst_full.yaml. Fitted by GSL multifit_nlinear (trust region, 4 starts) on whole curves (shear stress, dilation, CNS normal stress) of the DEM tests: cnl_17 [weight 1, DEM 078a4dd8b6eb1694 cf6e0953fe308159; RMSE tau 0.781121 kPa, v 0.0270096 mm] cnl_34 [weight 1, DEM f6afc40407b4248b 8283972547561c72; RMSE tau 1.29585 kPa, v 0.027527 mm] cnl_50 [weight 1, DEM 997baffcedba16ad c98ab2739bf55ab8; RMSE tau 1.67354 kPa, v 0.0200346 mm] cns_34 [weight 1, DEM 37edd654b14148a3 ab8215e62f40968a; RMSE tau 2.58454 kPa, v 0.0233022 mm, sigma_n 0.903176 kPa]. Lab targets: none. Pull-out targets: cyclic_R-34-A20.yaml degradation_factor 0.32 (weight 20, fitted 0.32) cyclic_R-34-A2.5.yaml post_cyclic_factor 1.2 (weight 20, fitted 1.07511). Fitted: de_zeta 0.133047 +- 0.000394004 ; psi_formed 0.0155917 +- inf ; not constrained by the data: psi_formed: no effect on the residuals at the optimum (a direction of singular value 0); held at its fitted value for the others' standard deviations; Other constants are the start model's. Report: calibration.md of the run."
soil: ../../../../models/soils/fujian_sand_dense.yaml
surface:
  name: "turned steel (rough)"
  R_max: 0.38 mm
  hardness_HRA: 59
  source: start model
friction:
  delta_peak: 41.049 deg
  delta_cs: 30.1172 deg
  source: delta_cs fitted or from the start model; delta_peak the model's CNL peak at 34 kPa
cns_model:
  k_t: 19921 kPa/mm
  k_n: 1019.22 kPa/mm
  n_e: 1
  h_hat: 15.1706
  A_d: 0.436502
  n_d: 1.26151
  n_b: 2.65689
  c_alpha: 500 1/m
  A_z: 0.3
  c_zeta: 20000 1/m
  de_zeta: 0.133047
  psi_formed: 0.0155917
  band_thickness_d50: {smooth: 26.4133, rough: 26.4133}   # t_s of this model (fitted, or the start model's)
  unloading_ratio: 2.5
