# dem_rough_labfirst_cyclic.yaml, turned steel (rough): CNS interface model calibrated by `aspi calibrate` on DEM direct shear.
kind: interface
name: "Lab-first DEM box, monotonic and two-way CNS cycles of 2.5 and 10 mm"
provenance: "Calibrated by aspi calibrate dem_rough_labfirst_cyclic.yaml on 2026-12-18T14:01:20Z with the DEM engine at commit 0a5051f601fd (dem_reference/, one thread, seeds 1 2). Start model: fujian_sand_rough_dem_labfirst.yaml. Fitted by GSL multifit_nlinear (trust region, 3 starts) on whole curves (shear stress, dilation, CNS normal stress) of the DEM tests: cnl_17 [weight 1, DEM de9dfbad037b5305 deeb41e2c53781d0; RMSE tau 0.97762 kPa, v 0.0656906 mm] cnl_34 [weight 1, DEM ac88bb3441fe0d04 be8b9e931bc8b549; RMSE tau 1.5965 kPa, v 0.0323804 mm] cnl_50 [weight 1, DEM 338ba76839864102 7f8ad456e78bdd1b; RMSE tau 1.88761 kPa, v 0.0330686 mm] cns_34 [weight 1, DEM 8ee86c3985036a28 ec28fe717431f21d; RMSE tau 3.98617 kPa, v 0.0218457 mm, sigma_n 1.70702 kPa] cns_34_cyc [weight 1, DEM dc084d3e3ebf024a 57b66cd8ce10c863; RMSE tau 5.19986 kPa, v 0.094672 mm, sigma_n 3.38558 kPa] cns_34_cyc10 [weight 1, DEM 3dc614922f49ae64 96cee2eb6f338729; RMSE tau 4.73591 kPa, v 0.24543 mm, sigma_n 11.9864 kPa]. Lab targets: none. Fitted: c_alpha 619.195 +- 106.679 1/m; A_z 1.27132 +- 0.126606 ; c_zeta 128914 +- 2.9847e+07 1/m; de_zeta 0.0683954 +- 0.00134411 ; psi_formed 0.299455 +- 170.412 ; not constrained by the data: c_zeta: relative standard deviation 2.3e+02; psi_formed: relative standard deviation 5.7e+02; Other constants are the start model's. Report: calibration.md of the run."
soil: ../../../../models/soils/fujian_sand_dense.yaml
surface:
  name: "turned steel (rough)"
  R_max: 0.38 mm
  hardness_HRA: 59
  source: start model
friction:
  delta_peak: 41.3854 deg
  delta_cs: 29.446 deg
  source: delta_cs fitted or from the start model; delta_peak the model's CNL peak at 34 kPa
cns_model:
  k_t: 19917.8 kPa/mm
  k_n: 1002.32 kPa/mm
  n_e: 1
  h_hat: 9.79659
  A_d: 0.35853
  n_d: 1.82771
  n_b: 3.20478
  c_alpha: 619.195 1/m
  A_z: 1.27132
  c_zeta: 128914 1/m
  de_zeta: 0.0683954
  psi_formed: 0.299455
  band_thickness_d50: {smooth: 24.7479, rough: 24.7479}   # t_s of this model (fitted, or the start model's)
  unloading_ratio: 2.5
