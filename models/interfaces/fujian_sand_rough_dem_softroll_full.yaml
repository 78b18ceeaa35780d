# fujian_sand_rough_dem_softroll_full.yaml, turned steel (rough): CNS interface model calibrated by `aspi calibrate` on DEM direct shear.
kind: interface
name: "Fujian sand on rough turned steel, fitted to the full-size soft-rolling DEM box"
provenance: "Calibrated by aspi calibrate fujian_sand_rough_dem_softroll_full.yaml on 2026-12-18T18:47:47Z with the DEM engine at commit 439ffc5f2cbd (dem_reference/, one thread, seeds 1 2). Start model: fujian_sand_rough.yaml. Fitted by GSL multifit_nlinear (trust region, 3 starts) on whole curves (shear stress, dilation, CNS normal stress) of the DEM tests: cnl_17 [weight 1, DEM c5ca5b65beb0642d f5d95ddc6ceba838; RMSE tau 0.854578 kPa, v 0.0280821 mm] cnl_34 [weight 1, DEM 146c3a66caebc96a d6ecb784e3965f83; RMSE tau 1.18822 kPa, v 0.0209728 mm] cnl_50 [weight 1, DEM 49a951db1256a724 86270cfb6c2980e9; RMSE tau 1.92981 kPa, v 0.0315354 mm] cns_34 [weight 1, DEM 89c753acca83e3b0 19322bc31ba7ebe5; RMSE tau 2.33482 kPa, v 0.0149309 mm, sigma_n 0.853289 kPa]. Lab targets: none. Fitted: delta_cs 30.3912 +- 0.281097 deg; n_b 2.71749 +- 0.0815961 ; k_t 19910.4 +- inf kPa/mm; k_n 668.886 +- 39.5352 kPa/mm; h_hat 14.0929 +- 0.443259 ; band_thickness 11.1708 +- 0.17407 mm; A_d 0.324658 +- 0.0266463 ; n_d 3.14272 +- 0.523318 ; not constrained by the data: k_t: pinned at its upper bound; Other constants are the start model's. Report: calibration.md of the run."
soil: ../soils/fujian_sand_dense.yaml
surface:
  name: "turned steel (rough)"
  R_max: 0.38 mm
  hardness_HRA: 59
  source: start model
friction:
  delta_peak: 41.0664 deg
  delta_cs: 30.3912 deg
  source: delta_cs fitted or from the start model; delta_peak the model's CNL peak at 34 kPa
cns_model:
  k_t: 19910.4 kPa/mm
  k_n: 668.886 kPa/mm
  n_e: 1
  h_hat: 14.0929
  A_d: 0.324658
  n_d: 3.14272
  n_b: 2.71749
  c_alpha: 500 1/m
  A_z: 0.3
  c_zeta: 20000 1/m
  de_zeta: 0.18
  psi_formed: 0.05
  band_thickness_d50: {smooth: 29.7887, rough: 29.7887}   # t_s of this model (fitted, or the start model's)
  unloading_ratio: 2.5
fit:
  source: "aspi calibrate: asymptotic normal of the least-squares fit, sd from s^2 (J^T J)^-1 (none: not determined by the data); the values are this file's keys"
  parameters:
    - {name: delta_cs, key: friction.delta_cs, value: 30.3912 deg, sd: 0.281097 deg}
    - {name: n_b, key: cns_model.n_b, value: 2.71749, sd: 0.0815961}
    - {name: k_t, key: cns_model.k_t, value: 19910.4 kPa/mm, sd: none}
    - {name: k_n, key: cns_model.k_n, value: 668.886 kPa/mm, sd: 39.5352 kPa/mm}
    - {name: h_hat, key: cns_model.h_hat, value: 14.0929, sd: 0.443259}
    - {name: band_thickness, key: none, value: 11.1708 mm, sd: 0.17407 mm}
    - {name: A_d, key: cns_model.A_d, value: 0.324658, sd: 0.0266463}
    - {name: n_d, key: cns_model.n_d, value: 3.14272, sd: 0.523318}
  correlation:
    - [1, -0.8719, 0, -0.1244, -0.1918, -0.6867, 0.6191, -0.31]
    - [-0.8719, 1, 0, 0.06314, -0.2311, 0.3657, -0.6536, 0.411]
    - [0, 0, 1, 0, 0, 0, 0, 0]
    - [-0.1244, 0.06314, 0, 1, -0.06003, -0.1538, -0.03347, -0.04874]
    - [-0.1918, -0.2311, 0, -0.06003, 1, 0.7207, 0.01626, -0.1496]
    - [-0.6867, 0.3657, 0, -0.1538, 0.7207, 1, -0.4284, 0.1897]
    - [0.6191, -0.6536, 0, -0.03347, 0.01626, -0.4284, 1, -0.9305]
    - [-0.31, 0.411, 0, -0.04874, -0.1496, 0.1897, -0.9305, 1]
