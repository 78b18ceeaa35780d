# dem_smooth_labfirst_cyclic.yaml, raw seamless steel (smooth): CNS interface model calibrated by `aspi calibrate` on DEM direct shear.
kind: interface
name: "Lab-first smooth DEM box, monotonic and two-way CNS cycles of 2.5 and 10 mm"
provenance: "Calibrated by aspi calibrate dem_smooth_labfirst_cyclic.yaml on 2026-12-18T17:03:21Z with the DEM engine at commit ba9c2827c1bc (dem_reference/, one thread, seeds 1 2). Start model: fujian_sand_smooth_dem_labfirst.yaml. Fitted by GSL multifit_nlinear (trust region, 3 starts) on whole curves (shear stress, dilation, CNS normal stress) of the DEM tests: cnl_17 [weight 1, DEM 47d6433a5b81af0d 6049ab8779eb5018; RMSE tau 1.33509 kPa, v 0.0070104 mm] cnl_34 [weight 1, DEM 300b8fd072d189c6 c5b201802c2034ef; RMSE tau 2.46506 kPa, v 0.00710109 mm] cnl_50 [weight 1, DEM 042176dbc43afa8c 8ee93fc4e0968c31; RMSE tau 3.4269 kPa, v 0.0068775 mm] cns_34 [weight 1, DEM 27f945cbfe911c4a a3a765668de2e263; RMSE tau 2.37626 kPa, v 0.00609606 mm, sigma_n 0.452038 kPa] cns_34_cyc [weight 1, DEM 04953e9769f8f114 cc78fa12b13e5bd9; RMSE tau 4.62299 kPa, v 0.145154 mm, sigma_n 7.24421 kPa] cns_34_cyc10 [weight 1, DEM cd789871b1c57912 c962580dcc99052b; RMSE tau 2.20045 kPa, v 0.025173 mm, sigma_n 1.29194 kPa]. Lab targets: none. Fitted: c_alpha 10.0001 +- inf 1/m; A_z 0.933022 +- 0.0307312 ; c_zeta 5248.07 +- inf 1/m; de_zeta 0.0250594 +- inf ; psi_formed 0.0056021 +- inf ; not constrained by the data: c_alpha: pinned at its lower bound; c_zeta: no effect on the residuals at the optimum (a direction of singular value 0); held at its fitted value for the others' standard deviations; de_zeta: no effect on the residuals at the optimum (a direction of singular value 0); held at its fitted value for the others' standard deviations; psi_formed: no effect on the residuals at the optimum (a direction of singular value 0); held at its fitted value for the others' standard deviations; Other constants are the start model's. Report: calibration.md of the run."
soil: ../../../../models/soils/fujian_sand_dense.yaml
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
  c_alpha: 10.0001 1/m
  A_z: 0.933022
  c_zeta: 5248.07 1/m
  de_zeta: 0.0250594
  psi_formed: 0.0056021
  band_thickness_d50: {smooth: 106.666, rough: 106.666}   # t_s of this model (fitted, or the start model's)
  unloading_ratio: 2.5
  cohesion: 0.474014 kPa
