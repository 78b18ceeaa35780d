# fujian_sand_rough_programme.yaml, turned steel (rough): CNS interface model calibrated by `aspi calibrate` on DEM direct shear.
kind: interface
name: "Fujian sand on rough turned steel, DEM curve shapes, lab friction and the measured pull-outs"
provenance: "Calibrated by aspi calibrate fujian_sand_rough_programme.yaml on 2026-12-18T08:03:26Z with the DEM engine at commit 1428c91cfe5e (dem_reference/, one thread, seeds 1 2 3), DEM slips and dilations divided by the particle-size scale f_s = 4 (CNS stiffness times f_s). Start model: fujian_sand_rough.yaml. Fitted by GSL multifit_nlinear (trust region, 1 starts) on whole curves (shear stress, dilation, CNS normal stress) of the DEM tests: cnl_17 [weight 1, DEM bdc8a011876e35e6 4ad9b503356ed0b9 c14bdea9ee1c48b0; RMSE tau 10.7401 kPa, v 0.253868 mm] cnl_34 [weight 1, DEM 1ef6220eda822323 875e53232dc2fa4c a7858c69bdb14f75; RMSE tau 20.238 kPa, v 0.23585 mm] cnl_50 [weight 1, DEM 7097123894ff7dfd 3bc4652f76b92b2a fb7b6834fd70e14b; RMSE tau 29.2102 kPa, v 0.242139 mm] cns_34 [weight 1, DEM 86dba05b42ab15d9 727fa109070d6606 bf7125d53a4692f7; RMSE tau 54.2653 kPa, v 0.217954 mm, sigma_n 45.8691 kPa]. Lab targets: peak_friction_angle at 34 kPa 37.9 deg (weight 50, fitted 39.3725 deg) critical_friction_angle at 34 kPa 33.5 deg (weight 50, fitted 33.4928 deg). Pull-out targets: pullout_rough_17.yaml peak_resistance 5.63 kN/m (weight 50, fitted 4.9373) pullout_rough_34.yaml peak_resistance 9.49 kN/m (weight 50, fitted 9.77037) pullout_rough_50.yaml peak_resistance 14.02 kN/m (weight 50, fitted 14.2459) pullout_rough_34.yaml critical_displacement 2.85 mm (weight 50, fitted 2.83897) pullout_rough_34.yaml peak_displacement 5 mm (weight 50, fitted 4.86) cyclic_R-34-A20.yaml degradation_factor 0.32 (weight 50, fitted 0.321665) cyclic_R-34-A2.5.yaml post_cyclic_factor 1.2 (weight 50, fitted 1.20956). Fitted: n_b 1.80998 +- 0.177275 ; h_hat 8.6865 +- 1.27911 ; band_thickness 7.31499 +- 0.34782 mm; A_d 0.627632 +- 0.0261291 ; de_zeta 0.172333 +- 0.00282698 ; not constrained by the data: none Other constants are the start model's. Report: calibration.md of the run."
soil: ../soils/fujian_sand_dense.yaml
surface:
  name: "turned steel (rough)"
  R_max: 0.38 mm
  hardness_HRA: 59
  source: start model
friction:
  delta_peak: 39.3725 deg
  delta_cs: 33.5 deg
  source: delta_cs fitted or from the start model; delta_peak the model's CNL peak at 34 kPa
cns_model:
  k_t: 200 kPa/mm
  k_n: 400 kPa/mm
  n_e: 1
  h_hat: 8.6865
  A_d: 0.627632
  n_d: 2
  n_b: 1.80998
  c_alpha: 500 1/m
  A_z: 0.3
  c_zeta: 20000 1/m
  de_zeta: 0.172333
  psi_formed: 0.05
  band_thickness_d50: {smooth: 19.5066, rough: 19.5066}   # t_s of this model (fitted, or the start model's)
  unloading_ratio: 2.5
fit:
  source: "aspi calibrate: asymptotic normal of the least-squares fit, sd from s^2 (J^T J)^-1 (none: not determined by the data); the values are this file's keys"
  parameters:
    - {name: n_b, key: cns_model.n_b, value: 1.80998, sd: 0.177275}
    - {name: h_hat, key: cns_model.h_hat, value: 8.6865, sd: 1.27911}
    - {name: band_thickness, key: none, value: 7.31499 mm, sd: 0.34782 mm}
    - {name: A_d, key: cns_model.A_d, value: 0.627632, sd: 0.0261291}
    - {name: de_zeta, key: cns_model.de_zeta, value: 0.172333, sd: 0.00282698}
  correlation:
    - [1, -0.9541, -0.9323, 0.3102, 0.7732]
    - [-0.9541, 1, 0.9951, -0.5805, -0.8879]
    - [-0.9323, 0.9951, 1, -0.6237, -0.9072]
    - [0.3102, -0.5805, -0.6237, 1, 0.7157]
    - [0.7732, -0.8879, -0.9072, 0.7157, 1]
