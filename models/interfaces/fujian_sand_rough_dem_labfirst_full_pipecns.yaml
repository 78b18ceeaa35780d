# fujian_sand_rough_dem_labfirst_full_pipecns.yaml, turned steel (rough): CNS interface model calibrated by `aspi calibrate` on DEM direct shear.
kind: interface
name: "Fujian sand on rough turned steel, fitted to the full-size lab-first DEM box with CNS at the pull-out confinement"
provenance: "Calibrated by aspi calibrate fujian_sand_rough_dem_labfirst_full_pipecns.yaml on 2026-12-21T18:21:03Z with the DEM engine at commit 326f301b879a (dem_reference/, one thread, seeds 1 2). Start model: fujian_sand_rough.yaml. Fitted by GSL multifit_nlinear (trust region, 3 starts) on whole curves (shear stress, dilation, CNS normal stress) of the DEM tests: cnl_17 [weight 1, DEM 078a4dd8b6eb1694 cf6e0953fe308159; RMSE tau 0.812588 kPa, v 0.0203291 mm] cnl_34 [weight 1, DEM f6afc40407b4248b 8283972547561c72; RMSE tau 1.29336 kPa, v 0.0287059 mm] cnl_50 [weight 1, DEM 997baffcedba16ad c98ab2739bf55ab8; RMSE tau 1.7245 kPa, v 0.0277039 mm] cns_34 [weight 1, DEM 37edd654b14148a3 ab8215e62f40968a; RMSE tau 2.59356 kPa, v 0.037462 mm, sigma_n 1.26035 kPa] pipe_17 [weight 1, DEM e15ac1c5ba6c55a9 8851f36c7a827ce4; RMSE tau 1.03533 kPa, v 0.0146394 mm, sigma_n 1.05251 kPa] pipe_34 [weight 1, DEM c662d0c0f90f13c1 bf036e33815ffd5c; RMSE tau 1.44478 kPa, v 0.0147837 mm, sigma_n 0.730934 kPa] pipe_50 [weight 1, DEM aef5d213e8d50290 fd09859b086660c5; RMSE tau 2.00327 kPa, v 0.0356678 mm, sigma_n 0.868991 kPa]. Lab targets: none. Fitted: delta_cs 30.1329 +- 0.171374 deg; n_b 2.81811 +- 0.0551088 ; k_t 19963.8 +- inf kPa/mm; k_n 1318.5 +- 118.907 kPa/mm; h_hat 14.3144 +- 0.323363 ; band_thickness 9.80472 +- 0.0889123 mm; A_d 0.347751 +- 0.0198294 ; n_d 2.42327 +- 0.326575 ; not constrained by the data: k_t: pinned at its upper bound; Other constants are the start model's. Report: calibration.md of the run."
soil: ../soils/fujian_sand_dense.yaml
surface:
  name: "turned steel (rough)"
  R_max: 0.38 mm
  hardness_HRA: 59
  source: start model
friction:
  delta_peak: 41.3714 deg
  delta_cs: 30.1329 deg
  source: delta_cs fitted or from the start model; delta_peak the model's CNL peak at 34 kPa
cns_model:
  k_t: 19963.8 kPa/mm
  k_n: 1318.5 kPa/mm
  n_e: 1
  h_hat: 14.3144
  A_d: 0.347751
  n_d: 2.42327
  n_b: 2.81811
  c_alpha: 500 1/m
  A_z: 0.3
  c_zeta: 20000 1/m
  de_zeta: 0.18
  psi_formed: 0.05
  band_thickness_d50: {smooth: 26.1459, rough: 26.1459}   # t_s of this model (fitted, or the start model's)
  unloading_ratio: 2.5
fit:
  source: "aspi calibrate: asymptotic normal of the least-squares fit, sd from s^2 (J^T J)^-1 (none: not determined by the data); the values are this file's keys"
  parameters:
    - {name: delta_cs, key: friction.delta_cs, value: 30.1329 deg, sd: 0.171374 deg}
    - {name: n_b, key: cns_model.n_b, value: 2.81811, sd: 0.0551088}
    - {name: k_t, key: cns_model.k_t, value: 19963.8 kPa/mm, sd: none}
    - {name: k_n, key: cns_model.k_n, value: 1318.5 kPa/mm, sd: 118.907 kPa/mm}
    - {name: h_hat, key: cns_model.h_hat, value: 14.3144, sd: 0.323363}
    - {name: band_thickness, key: none, value: 9.80472 mm, sd: 0.0889123 mm}
    - {name: A_d, key: cns_model.A_d, value: 0.347751, sd: 0.0198294}
    - {name: n_d, key: cns_model.n_d, value: 2.42327, sd: 0.326575}
  correlation:
    - [1, -0.8542, 0, -0.1322, -0.04717, -0.5994, 0.5731, -0.2504]
    - [-0.8542, 1, 0, 0.03792, -0.3486, 0.3298, -0.6341, 0.3694]
    - [0, 0, 1, 0, 0, 0, 0, 0]
    - [-0.1322, 0.03792, 0, 1, -0.1231, -0.3839, -0.06028, -0.05417]
    - [-0.04717, -0.3486, 0, -0.1231, 1, 0.5904, 0.2532, -0.3463]
    - [-0.5994, 0.3298, 0, -0.3839, 0.5904, 1, -0.3254, 0.1313]
    - [0.5731, -0.6341, 0, -0.06028, 0.2532, -0.3254, 1, -0.9236]
    - [-0.2504, 0.3694, 0, -0.05417, -0.3463, 0.1313, -0.9236, 1]
