# fujian_sand_rough_dem_labfirst.yaml, turned steel (rough): CNS interface model calibrated by `aspi calibrate` on DEM direct shear.
kind: interface
name: "Fujian sand on rough turned steel, fitted to the lab-first DEM box"
provenance: "Calibrated by aspi calibrate fujian_sand_rough_dem_labfirst.yaml on 2026-12-18T13:07:33Z with the DEM engine at commit 7ba01dc19e8a (dem_reference/, one thread, seeds 1 2 3). Start model: fujian_sand_rough.yaml. Fitted by GSL multifit_nlinear (trust region, 3 starts) on whole curves (shear stress, dilation, CNS normal stress) of the DEM tests: cnl_17 [weight 1, DEM de9dfbad037b5305 deeb41e2c53781d0 318f58c8020a00df; RMSE tau 0.83204 kPa, v 0.0282248 mm] cnl_34 [weight 1, DEM ac88bb3441fe0d04 be8b9e931bc8b549 d089948995ca12ba; RMSE tau 1.17129 kPa, v 0.0190223 mm] cnl_50 [weight 1, DEM 338ba76839864102 7f8ad456e78bdd1b 5e36cc3ab4abce0c; RMSE tau 1.8873 kPa, v 0.0275566 mm] cns_34 [weight 1, DEM 8ee86c3985036a28 ec28fe717431f21d ce4a7831abed104e; RMSE tau 2.60589 kPa, v 0.0255794 mm, sigma_n 1.26132 kPa]. Lab targets: none. Fitted: delta_cs 29.446 +- 0.182971 deg; n_b 3.20478 +- 0.0698145 ; k_t 19917.8 +- inf kPa/mm; k_n 1002.32 +- 82.9325 kPa/mm; h_hat 9.79659 +- 0.268546 ; band_thickness 9.28045 +- 0.0819506 mm; A_d 0.35853 +- 0.0226199 ; n_d 1.82771 +- 0.30861 ; not constrained by the data: k_t: pinned at its upper bound; Other constants are the start model's. Report: calibration.md of the run."
soil: ../soils/fujian_sand_dense.yaml
surface:
  name: "turned steel (rough)"
  R_max: 0.38 mm
  hardness_HRA: 59
  source: start model
friction:
  delta_peak: 41.3853 deg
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
  de_zeta: 0.18
  psi_formed: 0.05
  band_thickness_d50: {smooth: 24.7479, rough: 24.7479}   # t_s of this model (fitted, or the start model's)
  unloading_ratio: 2.5
fit:
  source: "aspi calibrate: asymptotic normal of the least-squares fit, sd from s^2 (J^T J)^-1 (none: not determined by the data); the values are this file's keys"
  parameters:
    - {name: delta_cs, key: friction.delta_cs, value: 29.446 deg, sd: 0.182971 deg}
    - {name: n_b, key: cns_model.n_b, value: 3.20478, sd: 0.0698145}
    - {name: k_t, key: cns_model.k_t, value: 19917.8 kPa/mm, sd: none}
    - {name: k_n, key: cns_model.k_n, value: 1002.32 kPa/mm, sd: 82.9325 kPa/mm}
    - {name: h_hat, key: cns_model.h_hat, value: 9.79659, sd: 0.268546}
    - {name: band_thickness, key: none, value: 9.28045 mm, sd: 0.0819506 mm}
    - {name: A_d, key: cns_model.A_d, value: 0.35853, sd: 0.0226199}
    - {name: n_d, key: cns_model.n_d, value: 1.82771, sd: 0.30861}
  correlation:
    - [1, -0.7563, 0, -0.1333, -0.007549, -0.5153, 0.6557, -0.3509]
    - [-0.7563, 1, 0, 0.0355, -0.5184, 0.1233, -0.7332, 0.5378]
    - [0, 0, 1, 0, 0, 0, 0, 0]
    - [-0.1333, 0.0355, 0, 1, -0.07766, -0.3154, -0.04918, -0.04101]
    - [-0.007549, -0.5184, 0, -0.07766, 1, 0.6054, 0.2282, -0.3272]
    - [-0.5153, 0.1233, 0, -0.3154, 0.6054, 1, -0.3617, 0.1931]
    - [0.6557, -0.7332, 0, -0.04918, 0.2282, -0.3617, 1, -0.9173]
    - [-0.3509, 0.5378, 0, -0.04101, -0.3272, 0.1931, -0.9173, 1]
