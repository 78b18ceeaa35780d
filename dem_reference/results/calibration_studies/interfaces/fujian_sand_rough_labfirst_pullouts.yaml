# fujian_sand_rough_labfirst_pullouts.yaml, turned steel (rough): CNS interface model calibrated by `aspi calibrate` on DEM direct shear.
kind: interface
name: "Fujian sand on rough turned steel, lab-first DEM curves and two cyclic pull-out factors"
provenance: "Calibrated by aspi calibrate fujian_sand_rough_labfirst_pullouts.yaml on 2026-12-18T13:29:14Z with the DEM engine at commit 7309ecc1393e (dem_reference/, one thread, seeds 1 2 3). Start model: fujian_sand_rough_dem_labfirst.yaml. Fitted by GSL multifit_nlinear (trust region, 1 starts) on whole curves (shear stress, dilation, CNS normal stress) of the DEM tests: cnl_17 [weight 1, DEM de9dfbad037b5305 deeb41e2c53781d0 318f58c8020a00df; RMSE tau 0.832039 kPa, v 0.0282247 mm] cnl_34 [weight 1, DEM ac88bb3441fe0d04 be8b9e931bc8b549 d089948995ca12ba; RMSE tau 1.17129 kPa, v 0.0190222 mm] cnl_50 [weight 1, DEM 338ba76839864102 7f8ad456e78bdd1b 5e36cc3ab4abce0c; RMSE tau 1.88731 kPa, v 0.0275566 mm] cns_34 [weight 1, DEM 8ee86c3985036a28 ec28fe717431f21d ce4a7831abed104e; RMSE tau 2.60587 kPa, v 0.0255795 mm, sigma_n 1.26133 kPa]. Lab targets: none. Pull-out targets: cyclic_R-34-A20.yaml degradation_factor 0.32 (weight 20, fitted 0.32) cyclic_R-34-A2.5.yaml post_cyclic_factor 1.2 (weight 20, fitted 1.05534). Fitted: de_zeta 0.13286 +- 0.000468579 ; psi_formed 0.001 +- inf ; not constrained by the data: psi_formed: pinned at its lower bound; Other constants are the start model's. Report: calibration.md of the run."
soil: ../../../../models/soils/fujian_sand_dense.yaml
surface:
  name: "turned steel (rough)"
  R_max: 0.38 mm
  hardness_HRA: 59
  source: start model
friction:
  delta_peak: 41.3854 deg
  delta_cs: 29.446 deg
  source: delta_cs fitted or from the start model; delta_peak the model's CNL peak at 34 kPa
cns_model:
  k_t: 19917.8 kPa/mm
  k_n: 1002.32 kPa/mm
  n_e: 1
  h_hat: 9.79659
  A_d: 0.35853
  n_d: 1.82771
  n_b: 3.20478
  c_alpha: 500 1/m
  A_z: 0.3
  c_zeta: 20000 1/m
  de_zeta: 0.13286
  psi_formed: 0.001
  band_thickness_d50: {smooth: 24.7479, rough: 24.7479}   # t_s of this model (fitted, or the start model's)
  unloading_ratio: 2.5
