# fujian_sand_rough_dem_labfirst_full.yaml, turned steel (rough): CNS interface model calibrated by `aspi calibrate` on DEM direct shear.
kind: interface
name: "Fujian sand on rough turned steel, fitted to the full-size lab-first DEM box"
provenance: "Calibrated by aspi calibrate fujian_sand_rough_dem_labfirst_full.yaml on 2026-12-18T17:35:01Z with the DEM engine at commit c15cdda97fb1 (dem_reference/, one thread, seeds 1 2). Start model: fujian_sand_rough.yaml. Fitted by GSL multifit_nlinear (trust region, 3 starts) on whole curves (shear stress, dilation, CNS normal stress) of the DEM tests: cnl_17 [weight 1, DEM 078a4dd8b6eb1694 cf6e0953fe308159; RMSE tau 0.781118 kPa, v 0.0270094 mm] cnl_34 [weight 1, DEM f6afc40407b4248b 8283972547561c72; RMSE tau 1.29585 kPa, v 0.0275269 mm] cnl_50 [weight 1, DEM 997baffcedba16ad c98ab2739bf55ab8; RMSE tau 1.67355 kPa, v 0.0200348 mm] cns_34 [weight 1, DEM 37edd654b14148a3 ab8215e62f40968a; RMSE tau 2.58454 kPa, v 0.0233025 mm, sigma_n 0.903176 kPa]. Lab targets: none. Fitted: delta_cs 30.1172 +- 0.236686 deg; n_b 2.65689 +- 0.0709937 ; k_t 19921 +- inf kPa/mm; k_n 1019.22 +- 85.7183 kPa/mm; h_hat 15.1706 +- 0.444958 ; band_thickness 9.90498 +- 0.131877 mm; A_d 0.436502 +- 0.0315719 ; n_d 1.26151 +- 0.254869 ; not constrained by the data: k_t: pinned at its upper bound; Other constants are the start model's. Report: calibration.md of the run."
soil: ../soils/fujian_sand_dense.yaml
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
  de_zeta: 0.18
  psi_formed: 0.05
  band_thickness_d50: {smooth: 26.4133, rough: 26.4133}   # t_s of this model (fitted, or the start model's)
  unloading_ratio: 2.5
fit:
  source: "aspi calibrate: asymptotic normal of the least-squares fit, sd from s^2 (J^T J)^-1 (none: not determined by the data); the values are this file's keys"
  parameters:
    - {name: delta_cs, key: friction.delta_cs, value: 30.1172 deg, sd: 0.236686 deg}
    - {name: n_b, key: cns_model.n_b, value: 2.65689, sd: 0.0709937}
    - {name: k_t, key: cns_model.k_t, value: 19921 kPa/mm, sd: none}
    - {name: k_n, key: cns_model.k_n, value: 1019.22 kPa/mm, sd: 85.7183 kPa/mm}
    - {name: h_hat, key: cns_model.h_hat, value: 15.1706, sd: 0.444958}
    - {name: band_thickness, key: none, value: 9.90498 mm, sd: 0.131877 mm}
    - {name: A_d, key: cns_model.A_d, value: 0.436502, sd: 0.0315719}
    - {name: n_d, key: cns_model.n_d, value: 1.26151, sd: 0.254869}
  correlation:
    - [1, -0.8561, 0, -0.131, -0.1705, -0.6815, 0.6666, -0.2826]
    - [-0.8561, 1, 0, 0.06419, -0.2497, 0.3761, -0.7211, 0.4086]
    - [0, 0, 1, 0, 0, 0, 0, 0]
    - [-0.131, 0.06419, 0, 1, -0.06684, -0.185, -0.05098, -0.04556]
    - [-0.1705, -0.2497, 0, -0.06684, 1, 0.6638, 0.09857, -0.25]
    - [-0.6815, 0.3761, 0, -0.185, 0.6638, 1, -0.4657, 0.1926]
    - [0.6666, -0.7211, 0, -0.05098, 0.09857, -0.4657, 1, -0.8891]
    - [-0.2826, 0.4086, 0, -0.04556, -0.25, 0.1926, -0.8891, 1]
