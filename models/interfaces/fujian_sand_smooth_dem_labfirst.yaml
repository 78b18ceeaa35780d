# fujian_sand_smooth_dem_labfirst.yaml, raw seamless steel (smooth): CNS interface model calibrated by `aspi calibrate` on DEM direct shear.
kind: interface
name: "Fujian sand on smooth steel, fitted to the lab-first DEM box"
provenance: "Calibrated by aspi calibrate fujian_sand_smooth_dem_labfirst.yaml on 2026-12-18T13:24:49Z with the DEM engine at commit 7ba01dc19e8a (dem_reference/, one thread, seeds 1 2). Start model: fujian_sand_smooth.yaml. Fitted by GSL multifit_nlinear (trust region, 3 starts) on whole curves (shear stress, dilation, CNS normal stress) of the DEM tests: cnl_17 [weight 1, DEM 47d6433a5b81af0d 6049ab8779eb5018; RMSE tau 1.30556 kPa, v 0.00689698 mm] cnl_34 [weight 1, DEM 300b8fd072d189c6 c5b201802c2034ef; RMSE tau 2.40089 kPa, v 0.00701127 mm] cnl_50 [weight 1, DEM 042176dbc43afa8c 8ee93fc4e0968c31; RMSE tau 3.33643 kPa, v 0.00677729 mm] cns_34 [weight 1, DEM 27f945cbfe911c4a a3a765668de2e263; RMSE tau 2.31611 kPa, v 0.006011 mm, sigma_n 0.450657 kPa]. Lab targets: none. Fitted: delta_cs 18.662 +- 0.520255 deg; c_int 0.474014 +- 0.271959 kPa; n_b 0.05 +- inf ; h_hat 57.8182 +- 1.66915 ; band_thickness 39.9999 +- inf mm; A_d 0.35147 +- 0.0162278 ; n_d 0.05 +- inf ; k_t 20000 +- inf kPa/mm; k_n 1163.31 +- 498.438 kPa/mm; not constrained by the data: c_int: relative standard deviation 0.57; n_b: pinned at its lower bound; band_thickness: pinned at its upper bound; n_d: pinned at its lower bound; k_t: pinned at its upper bound; Other constants are the start model's. Report: calibration.md of the run."
soil: ../soils/fujian_sand_dense.yaml
surface:
  name: "raw seamless steel (smooth)"
  R_max: 0.015 mm
  hardness_HRA: 59
  source: start model
friction:
  delta_peak: 18.847 deg
  delta_cs: 18.662 deg
  source: delta_cs fitted or from the start model; delta_peak the model's CNL peak at 34 kPa
cns_model:
  k_t: 20000 kPa/mm
  k_n: 1163.31 kPa/mm
  n_e: 1
  h_hat: 57.8182
  A_d: 0.35147
  n_d: 0.05
  n_b: 0.05
  c_alpha: 500 1/m
  A_z: 0.3
  c_zeta: 20000 1/m
  de_zeta: 0.18
  psi_formed: 0.05
  band_thickness_d50: {smooth: 106.666, rough: 106.666}   # t_s of this model (fitted, or the start model's)
  unloading_ratio: 2.5
  cohesion: 0.474014 kPa
fit:
  source: "aspi calibrate: asymptotic normal of the least-squares fit, sd from s^2 (J^T J)^-1 (none: not determined by the data); the values are this file's keys"
  parameters:
    - {name: delta_cs, key: friction.delta_cs, value: 18.662 deg, sd: 0.520255 deg}
    - {name: c_int, key: cns_model.cohesion, value: 0.474014 kPa, sd: 0.271959 kPa}
    - {name: n_b, key: cns_model.n_b, value: 0.05, sd: none}
    - {name: h_hat, key: cns_model.h_hat, value: 57.8182, sd: 1.66915}
    - {name: band_thickness, key: none, value: 39.9999 mm, sd: none}
    - {name: A_d, key: cns_model.A_d, value: 0.35147, sd: 0.0162278}
    - {name: n_d, key: cns_model.n_d, value: 0.05, sd: none}
    - {name: k_t, key: cns_model.k_t, value: 20000 kPa/mm, sd: none}
    - {name: k_n, key: cns_model.k_n, value: 1163.31 kPa/mm, sd: 498.438 kPa/mm}
  correlation:
    - [1, -0.9173, 0, -0.118, 0, -0.07828, 0, 0, 0.06932]
    - [-0.9173, 1, 0, 0.01163, 0, -0.01148, 0, 0, -0.06316]
    - [0, 0, 1, 0, 0, 0, 0, 0, 0]
    - [-0.118, 0.01163, 0, 1, 0, 0.8282, 0, 0, 0.002197]
    - [0, 0, 0, 0, 1, 0, 0, 0, 0]
    - [-0.07828, -0.01148, 0, 0.8282, 0, 1, 0, 0, -0.2972]
    - [0, 0, 0, 0, 0, 0, 1, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 1, 0]
    - [0.06932, -0.06316, 0, 0.002197, 0, -0.2972, 0, 0, 1]
