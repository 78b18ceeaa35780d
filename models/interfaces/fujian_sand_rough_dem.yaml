# fujian_sand_rough_dem.yaml, turned steel (rough): CNS interface model calibrated by `aspi calibrate` on DEM direct shear.
kind: interface
name: "Fujian sand on rough turned steel, fitted to reduced DEM direct shear"
provenance: "Calibrated by aspi calibrate fujian_sand_rough.yaml on 2026-12-13T22:37:25Z with the DEM engine at commit 4b4599a86113+dirty (dem_reference/, one thread, seeds 1 2 3). Start model: fujian_sand_rough.yaml. Fitted by GSL multifit_nlinear (trust region, 3 starts) on whole curves (shear stress, dilation, CNS normal stress) of the DEM tests: cnl_17 [weight 1, DEM bdc8a011876e35e6 4ad9b503356ed0b9 c14bdea9ee1c48b0; RMSE tau 1.05298 kPa, v 0.0285561 mm] cnl_34 [weight 1, DEM 1ef6220eda822323 875e53232dc2fa4c a7858c69bdb14f75; RMSE tau 1.7256 kPa, v 0.0928376 mm] cnl_50 [weight 1, DEM 7097123894ff7dfd 3bc4652f76b92b2a fb7b6834fd70e14b; RMSE tau 2.69424 kPa, v 0.0651638 mm] cns_34 [weight 1, DEM 86dba05b42ab15d9 727fa109070d6606 bf7125d53a4692f7; RMSE tau 4.22819 kPa, v 0.0446907 mm, sigma_n 4.71368 kPa]. Lab targets: none. Fitted: delta_cs 38.1037 +- 0.252403 deg; n_b 2.40989 +- 0.0698299 ; k_t 19999.9 +- inf kPa/mm; h_hat 59.3007 +- 2.30694 ; band_thickness 12.9308 +- 0.16027 mm; A_d 0.29207 +- 0.00518729 ; n_d 19.9994 +- inf ; not constrained by the data: k_t: pinned at its upper bound; n_d: pinned at its upper bound; Other constants are the start model's. Report: calibration.md of the run."
soil: ../soils/fujian_sand_dense.yaml
surface:
  name: "turned steel (rough)"
  R_max: 0.38 mm
  hardness_HRA: 59
  source: start model
friction:
  delta_peak: 49.7199 deg
  delta_cs: 38.1037 deg
  source: delta_cs fitted or from the start model; delta_peak the model's CNL peak at 34 kPa
cns_model:
  k_t: 19999.9 kPa/mm
  k_n: 400 kPa/mm
  n_e: 1
  h_hat: 59.3007
  A_d: 0.29207
  n_d: 19.9994
  n_b: 2.40989
  c_alpha: 500 1/m
  A_z: 0.3
  c_zeta: 20000 1/m
  de_zeta: 0.18
  psi_formed: 0.05
  band_thickness_d50: {smooth: 34.4822, rough: 34.4822}   # t_s of this model (fitted, or the start model's)
  unloading_ratio: 2.5
# fit: the statistics of the fit above, appended from a refit of its spec from the stored DEM
# curves (aspi calibrate --no-run, 2026-12-22) that reproduced every value above byte for byte.
fit:
  source: "aspi calibrate: asymptotic normal of the least-squares fit, sd from s^2 (J^T J)^-1 (none: not determined by the data); the values are this file's keys"
  parameters:
    - {name: delta_cs, key: friction.delta_cs, value: 38.1037 deg, sd: 0.252403 deg}
    - {name: n_b, key: cns_model.n_b, value: 2.40989, sd: 0.0698299}
    - {name: k_t, key: cns_model.k_t, value: 19999.9 kPa/mm, sd: none}
    - {name: h_hat, key: cns_model.h_hat, value: 59.3007, sd: 2.30694}
    - {name: band_thickness, key: none, value: 12.9308 mm, sd: 0.16027 mm}
    - {name: A_d, key: cns_model.A_d, value: 0.29207, sd: 0.00518729}
    - {name: n_d, key: cns_model.n_d, value: 19.9994, sd: none}
  correlation:
    - [1, -0.8435, 0, -0.05452, -0.6818, 0.8413, 0]
    - [-0.8435, 1, 0, -0.2557, 0.3961, -0.7283, 0]
    - [0, 0, 1, 0, 0, 0, 0]
    - [-0.05452, -0.2557, 0, 1, 0.4307, -0.196, 0]
    - [-0.6818, 0.3961, 0, 0.4307, 1, -0.7181, 0]
    - [0.8413, -0.7283, 0, -0.196, -0.7181, 1, 0]
    - [0, 0, 0, 0, 0, 0, 1]
