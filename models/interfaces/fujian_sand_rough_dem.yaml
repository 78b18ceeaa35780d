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
