# dem_rough_cyclic.yaml, turned steel (rough): CNS interface model calibrated by `aspi calibrate` on DEM direct shear.
kind: interface
name: "Rough reduced DEM box, monotonic and two-way CNS cycles of 1 mm, dry and at 100 kPa suction"
provenance: "Calibrated by aspi calibrate dem_rough_cyclic.yaml on 2026-12-18T08:50:09Z with the DEM engine at commit a9dd936cd95e (dem_reference/, one thread, seeds 1 2); tests with suction: Laplace-Young bridges (pendular), DEM gamma_t 0.073 N/m x f_s 100 (capillary scaling law). Start model: fujian_sand_rough_dem_pendular.yaml. Fitted by GSL multifit_nlinear (trust region, 3 starts) on whole curves (shear stress, dilation, CNS normal stress) of the DEM tests: cnl_17 [weight 1, DEM bdc8a011876e35e6 4ad9b503356ed0b9; RMSE tau 2.47953 kPa, v 0.284771 mm] cnl_34 [weight 1, DEM 1ef6220eda822323 875e53232dc2fa4c; RMSE tau 3.84182 kPa, v 0.237643 mm] cnl_50 [weight 1, DEM 7097123894ff7dfd 3bc4652f76b92b2a; RMSE tau 4.40701 kPa, v 0.278348 mm] cns_34 [weight 1, DEM 86dba05b42ab15d9 727fa109070d6606; RMSE tau 14.2218 kPa, v 0.32004 mm, sigma_n 18.3639 kPa] cns_34_cyc [weight 1, DEM d326f95a2bd379f3 02dfdb8444161bdc; RMSE tau 6.02187 kPa, v 0.116297 mm, sigma_n 6.11293 kPa] cns_34_cyc_s100 [weight 1, suction 100 kPa, DEM c80101617e6c4b9b 1ebb5c14367b3d2a; RMSE tau 18.7506 kPa, v 0.16866 mm, sigma_n 8.06989 kPa]. Lab targets: none. Fitted: c_alpha 814.023 +- 301.758 1/m; A_z 2.96264 +- inf ; c_zeta 532.918 +- 706.684 1/m; de_zeta 0.160153 +- 0.089949 ; A_d 0.924799 +- 0.0806475 ; n_d 0.210434 +- 0.242792 ; band_thickness 8.6491 +- 0.254987 mm; h_hat 19.0389 +- 0.99469 ; psi_formed 0.427744 +- 0.645923 ; not constrained by the data: A_z: pinned at its upper bound; c_zeta: relative standard deviation 1.3; de_zeta: relative standard deviation 0.56; n_d: relative standard deviation 1.2; psi_formed: relative standard deviation 1.5; Other constants are the start model's. Report: calibration.md of the run."
soil: 
  kind: soil
  name: Fujian medium sand, dense (I_D 85 %)
  provenance: "Index properties, friction angles and unit weight: the thesis's laboratory data (docs/theory.md section 10). Shear-modulus law: docs/theory.md section 1 (Oztoprak & Bolton 2013, clean sand at 10 % interface strain). Critical-state line: judgement, see the comments below.\n"
  d50: 0.375 mm
  specific_gravity: 2.68
  e_max: 0.797
  e_min: 0.526
  relative_density: 0.85
  unit_weight: 17.0 kN/m^3
  phi_peak: 39.6 deg
  phi_cs: 32.8 deg
  shear_modulus:
    A: 126
    m: 1
    p_ref: 100 kPa
    G_ref: 100 kPa
    source: docs/theory.md section 1
  critical_state:
    e_Gamma: 0.78
    lambda: 0.02
    xi: 0.7
    rise_with_desaturation: 0.0252082
  retention:
    a: 0.124558 1/kPa
    n: 2.7106
    m: 0.631078
    source: van Genuchten (m = 1 - 1/n) fitted by aspi calibrate to the DEM's degree of saturation at 5 suctions (RMS of ln S_r 0.072166)
surface:
  name: "turned steel (rough)"
  R_max: 0.38 mm
  hardness_HRA: 59
  source: start model
friction:
  delta_peak: 48.7164 deg
  delta_cs: 38.1037 deg
  source: delta_cs fitted or from the start model; delta_peak the model's CNL peak at 34 kPa
cns_model:
  k_t: 19999.9 kPa/mm
  k_n: 400 kPa/mm
  n_e: 1
  h_hat: 19.0389
  A_d: 0.924799
  n_d: 0.210434
  n_b: 2.40989
  c_alpha: 814.023 1/m
  A_z: 2.96264
  c_zeta: 532.918 1/m
  de_zeta: 0.160153
  psi_formed: 0.427744
  band_thickness_d50: {smooth: 23.0643, rough: 23.0643}   # t_s of this model (fitted, or the start model's)
  unloading_ratio: 2.5
unsaturated:
  kappa_int: 0.703809
  capillary_cohesion: 3.03012 kPa
  hardening_stiffening: 1.51966
  band_thickening: 0.0815428
  source: start model
