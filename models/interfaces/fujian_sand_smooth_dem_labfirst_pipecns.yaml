# fujian_sand_smooth_dem_labfirst_pipecns.yaml, raw seamless steel (smooth): CNS interface model calibrated by `aspi calibrate` on DEM direct shear.
kind: interface
name: "Fujian sand on smooth steel, fitted to the lab-first DEM box with CNS at the pull-out confinement"
provenance: "Calibrated by aspi calibrate fujian_sand_smooth_dem_labfirst_pipecns.yaml on 2026-12-21T19:04:23Z with the DEM engine at commit 326f301b879a (dem_reference/, one thread, seeds 1 2). Start model: fujian_sand_smooth.yaml. Fitted by GSL multifit_nlinear (trust region, 3 starts) on whole curves (shear stress, dilation, CNS normal stress) of the DEM tests: cnl_17 [weight 1, DEM 47d6433a5b81af0d 6049ab8779eb5018; RMSE tau 1.3027 kPa, v 0.00693611 mm] cnl_34 [weight 1, DEM 300b8fd072d189c6 c5b201802c2034ef; RMSE tau 2.39512 kPa, v 0.00707863 mm] cnl_50 [weight 1, DEM 042176dbc43afa8c 8ee93fc4e0968c31; RMSE tau 3.32775 kPa, v 0.00684852 mm] cns_34 [weight 1, DEM 27f945cbfe911c4a a3a765668de2e263; RMSE tau 2.31145 kPa, v 0.00612973 mm, sigma_n 0.456985 kPa] pipe_17 [weight 1, DEM 5e7586ec3e8e8818 46021e9f2024e70d; RMSE tau 0.871159 kPa, v 0.00623859 mm, sigma_n 0.329587 kPa] pipe_34 [weight 1, DEM 9b697ea8f1aa982c d0a7f6cc79739e51; RMSE tau 1.62754 kPa, v 0.00612895 mm, sigma_n 0.377411 kPa] pipe_50 [weight 1, DEM 5a11541a43287ee9 1d9398f9e955a524; RMSE tau 2.32064 kPa, v 0.00588547 mm, sigma_n 0.410845 kPa]. Lab targets: none. Fitted: delta_cs 18.7929 +- 0.330292 deg; c_int 0.38901 +- 0.13531 kPa; n_b 0.05 +- inf ; h_hat 58.0707 +- 1.24893 ; band_thickness 39.9999 +- inf mm; A_d 0.352252 +- 0.0134082 ; n_d 0.05 +- inf ; k_t 20000 +- inf kPa/mm; k_n 857.342 +- 212.718 kPa/mm; not constrained by the data: n_b: pinned at its lower bound; band_thickness: pinned at its upper bound; n_d: pinned at its lower bound; k_t: pinned at its upper bound; Other constants are the start model's. Report: calibration.md of the run."
soil: ../soils/fujian_sand_dense.yaml
surface:
  name: "raw seamless steel (smooth)"
  R_max: 0.015 mm
  hardness_HRA: 59
  source: start model
friction:
  delta_peak: 18.9778 deg
  delta_cs: 18.7929 deg
  source: delta_cs fitted or from the start model; delta_peak the model's CNL peak at 34 kPa
cns_model:
  k_t: 20000 kPa/mm
  k_n: 857.342 kPa/mm
  n_e: 1
  h_hat: 58.0707
  A_d: 0.352252
  n_d: 0.05
  n_b: 0.05
  c_alpha: 500 1/m
  A_z: 0.3
  c_zeta: 20000 1/m
  de_zeta: 0.18
  psi_formed: 0.05
  band_thickness_d50: {smooth: 106.666, rough: 106.666}   # t_s of this model (fitted, or the start model's)
  unloading_ratio: 2.5
  cohesion: 0.38901 kPa
fit:
  source: "aspi calibrate: asymptotic normal of the least-squares fit, sd from s^2 (J^T J)^-1 (none: not determined by the data); the values are this file's keys"
  parameters:
    - {name: delta_cs, key: friction.delta_cs, value: 18.7929 deg, sd: 0.330292 deg}
    - {name: c_int, key: cns_model.cohesion, value: 0.38901 kPa, sd: 0.13531 kPa}
    - {name: n_b, key: cns_model.n_b, value: 0.05, sd: none}
    - {name: h_hat, key: cns_model.h_hat, value: 58.0707, sd: 1.24893}
    - {name: band_thickness, key: none, value: 39.9999 mm, sd: none}
    - {name: A_d, key: cns_model.A_d, value: 0.352252, sd: 0.0134082}
    - {name: n_d, key: cns_model.n_d, value: 0.05, sd: none}
    - {name: k_t, key: cns_model.k_t, value: 20000 kPa/mm, sd: none}
    - {name: k_n, key: cns_model.k_n, value: 857.342 kPa/mm, sd: 212.718 kPa/mm}
  correlation:
    - [1, -0.8835, 0, -0.1301, 0, -0.08605, 0, 0, 0.07115]
    - [-0.8835, 1, 0, 0.002058, 0, -0.01114, 0, 0, -0.06476]
    - [0, 0, 1, 0, 0, 0, 0, 0, 0]
    - [-0.1301, 0.002058, 0, 1, 0, 0.7483, 0, 0, 0.0087]
    - [0, 0, 0, 0, 1, 0, 0, 0, 0]
    - [-0.08605, -0.01114, 0, 0.7483, 0, 1, 0, 0, -0.4947]
    - [0, 0, 0, 0, 0, 0, 1, 0, 0]
    - [0, 0, 0, 0, 0, 0, 0, 1, 0]
    - [0.07115, -0.06476, 0, 0.0087, 0, -0.4947, 0, 0, 1]
