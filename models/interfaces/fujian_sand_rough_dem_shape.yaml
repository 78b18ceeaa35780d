# fujian_sand_rough_dem_shape.yaml, turned steel (rough): CNS interface model calibrated by `aspi calibrate` on DEM direct shear.
kind: interface
name: "Fujian sand on rough turned steel, DEM curve shapes with the lab friction"
provenance: "Calibrated by aspi calibrate fujian_sand_rough_lab.yaml on 2026-12-13T22:33:33Z with the DEM engine at commit 4b4599a86113+dirty (dem_reference/, one thread, seeds 1 2 3), DEM slips and dilations divided by the particle-size scale f_s = 4 (CNS stiffness times f_s). Start model: fujian_sand_rough.yaml. Fitted by GSL multifit_nlinear (trust region, 3 starts) on whole curves (shear stress, dilation, CNS normal stress) of the DEM tests: cnl_17 [weight 1, DEM bdc8a011876e35e6 4ad9b503356ed0b9 c14bdea9ee1c48b0; RMSE tau 4.71992 kPa, v 0.027606 mm] cnl_34 [weight 1, DEM 1ef6220eda822323 875e53232dc2fa4c a7858c69bdb14f75; RMSE tau 8.26173 kPa, v 0.0441741 mm] cnl_50 [weight 1, DEM 7097123894ff7dfd 3bc4652f76b92b2a fb7b6834fd70e14b; RMSE tau 12.0418 kPa, v 0.0379303 mm] cns_34 [weight 1, DEM 86dba05b42ab15d9 727fa109070d6606 bf7125d53a4692f7; RMSE tau 27.8131 kPa, v 0.0819814 mm, sigma_n 18.6686 kPa]. Lab targets: peak_friction_angle at 34 kPa 37.9 deg (weight 50, fitted 38.061 deg) critical_friction_angle at 34 kPa 33.5 deg (weight 50, fitted 33.5 deg). Fitted: n_b 0.972531 +- 0.0697761 ; k_t 18929.1 +- 128619 kPa/mm; h_hat 121.191 +- 67.3997 ; band_thickness 3.32235 +- 0.0959359 mm; A_d 0.40082 +- 0.0216507 ; n_d 20 +- inf ; not constrained by the data: k_t: relative standard deviation 6.8; h_hat: relative standard deviation 0.56; n_d: pinned at its upper bound; Other constants are the start model's. Report: calibration.md of the run."
soil: ../soils/fujian_sand_dense.yaml
surface:
  name: "turned steel (rough)"
  R_max: 0.38 mm
  hardness_HRA: 59
  source: start model
friction:
  delta_peak: 38.061 deg
  delta_cs: 33.5 deg
  source: delta_cs fitted or from the start model; delta_peak the model's CNL peak at 34 kPa
cns_model:
  k_t: 18929.1 kPa/mm
  k_n: 400 kPa/mm
  n_e: 1
  h_hat: 121.191
  A_d: 0.40082
  n_d: 20
  n_b: 0.972531
  c_alpha: 500 1/m
  A_z: 0.3
  c_zeta: 20000 1/m
  de_zeta: 0.18
  psi_formed: 0.05
  band_thickness_d50: {smooth: 8.8596, rough: 8.8596}   # t_s of this model (fitted, or the start model's)
  unloading_ratio: 2.5
