# fujian_sand_smooth_dem.yaml, raw seamless steel (smooth): CNS interface model calibrated by `aspi calibrate` on DEM direct shear.
kind: interface
name: "Fujian sand on smooth steel, fitted to reduced DEM direct shear"
provenance: "Calibrated by aspi calibrate fujian_sand_smooth.yaml on 2026-12-18T08:52:44Z with the DEM engine at commit c804519ee14e (dem_reference/, one thread, seeds 1 2). Start model: fujian_sand_smooth.yaml. Fitted by GSL multifit_nlinear (trust region, 3 starts) on whole curves (shear stress, dilation, CNS normal stress) of the DEM tests: cnl_17 [weight 1, DEM 09843d9689547863 06f2a93a1dc8438c; RMSE tau 1.83008 kPa, v 0.0241112 mm] cnl_34 [weight 1, DEM e25a91934af996ca d2f3b9f657e0089d; RMSE tau 3.52525 kPa, v 0.0211948 mm] cnl_50 [weight 1, DEM 165fbc1dad2546a0 31f7632918dc1f47; RMSE tau 5.11902 kPa, v 0.0217725 mm] cns_34 [weight 1, DEM f403f2245498844e 3cbf1b64513f9c61; RMSE tau 3.29003 kPa, v 0.0205972 mm, sigma_n 0.983815 kPa]. Lab targets: none. Fitted: delta_cs 22.8781 +- 0.864314 deg; c_int 1.18795 +- 0.464294 kPa; n_b 0.0510216 +- inf ; h_hat 2.43406 +- 0.15193 ; band_thickness 3.56324 +- 0.0765922 mm; A_d 10 +- inf ; n_d 0.05 +- inf ; k_t 19065.8 +- 2.02677e+06 kPa/mm; not constrained by the data: n_b: pinned at its lower bound; A_d: pinned at its upper bound; n_d: pinned at its lower bound; k_t: relative standard deviation 1.1e+02; Other constants are the start model's. Report: calibration.md of the run."
soil: ../soils/fujian_sand_dense.yaml
surface:
  name: "raw seamless steel (smooth)"
  R_max: 0.015 mm
  hardness_HRA: 59
  source: start model
friction:
  delta_peak: 23.004 deg
  delta_cs: 22.8781 deg
  source: delta_cs fitted or from the start model; delta_peak the model's CNL peak at 34 kPa
cns_model:
  k_t: 19065.8 kPa/mm
  k_n: 400 kPa/mm
  n_e: 1
  h_hat: 2.43406
  A_d: 10
  n_d: 0.05
  n_b: 0.0510216
  c_alpha: 500 1/m
  A_z: 0.3
  c_zeta: 20000 1/m
  de_zeta: 0.18
  psi_formed: 0.05
  band_thickness_d50: {smooth: 9.50197, rough: 9.50197}   # t_s of this model (fitted, or the start model's)
  unloading_ratio: 2.5
  cohesion: 1.18795 kPa
# fit: the statistics of the fit above, appended from a refit of its spec from the stored DEM
# curves (aspi calibrate --no-run, 2026-12-22) that reproduced every value above byte for byte.
fit:
  source: "aspi calibrate: asymptotic normal of the least-squares fit, sd from s^2 (J^T J)^-1 (none: not determined by the data); the values are this file's keys"
  parameters:
    - {name: delta_cs, key: friction.delta_cs, value: 22.8781 deg, sd: 0.864314 deg}
    - {name: c_int, key: cns_model.cohesion, value: 1.18795 kPa, sd: 0.464294 kPa}
    - {name: n_b, key: cns_model.n_b, value: 0.0510216, sd: none}
    - {name: h_hat, key: cns_model.h_hat, value: 2.43406, sd: 0.15193}
    - {name: band_thickness, key: none, value: 3.56324 mm, sd: 0.0765922 mm}
    - {name: A_d, key: cns_model.A_d, value: 10, sd: none}
    - {name: n_d, key: cns_model.n_d, value: 0.05, sd: none}
    - {name: k_t, key: cns_model.k_t, value: 19065.8 kPa/mm, sd: 2.02677e+06 kPa/mm}
  correlation:
    - [1, -0.8907, 0, 0.1081, 0.1125, 0, 0, -0.1695]
    - [-0.8907, 1, 0, -0.03084, -0.1323, 0, 0, -0.02363]
    - [0, 0, 1, 0, 0, 0, 0, 0]
    - [0.1081, -0.03084, 0, 1, 0.5313, 0, 0, -0.8109]
    - [0.1125, -0.1323, 0, 0.5313, 1, 0, 0, -0.1116]
    - [0, 0, 0, 0, 0, 1, 0, 0]
    - [0, 0, 0, 0, 0, 0, 1, 0]
    - [-0.1695, -0.02363, 0, -0.8109, -0.1116, 0, 0, 1]
