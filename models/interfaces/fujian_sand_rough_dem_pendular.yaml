# dem_rough_pendular.yaml, turned steel (rough): CNS interface model calibrated by `aspi calibrate` on DEM direct shear.
kind: interface
name: "Rough reduced DEM box at 34 kPa, pendular capillary bridges at 0-1000 kPa suction"
provenance: "Calibrated by aspi calibrate dem_rough_pendular.yaml on 2026-12-18T07:39:12Z with the DEM engine at commit c5880d569ee5 (dem_reference/, one thread, seeds 1 2); tests with suction: Laplace-Young bridges (pendular), DEM gamma_t 0.073 N/m x f_s 100 (capillary scaling law). Start model: fujian_sand_rough_dem.yaml. Fitted by GSL multifit_nlinear (trust region, 3 starts) on whole curves (shear stress, dilation, CNS normal stress) of the DEM tests: cnl_34 [weight 1, DEM 1ef6220eda822323 875e53232dc2fa4c; RMSE tau 1.95621 kPa, v 0.0801726 mm] cnl_34_s50 [weight 1, suction 50 kPa, DEM 2a7d3f41209224c1 e6b87a777785b5f6; RMSE tau 3.08931 kPa, v 0.0585714 mm] cnl_34_s100 [weight 1, suction 100 kPa, DEM 5e2f3fa73b3da5ab a398413cb8c6147a; RMSE tau 2.28714 kPa, v 0.0680184 mm] cnl_34_s200 [weight 1, suction 200 kPa, DEM e4e005e1bb6ce00a ef411d50ae8fb69b; RMSE tau 3.04242 kPa, v 0.0892803 mm] cnl_34_s500 [weight 1, suction 500 kPa, DEM f607139f523dcc6f 282d2218e28aa34e; RMSE tau 2.45364 kPa, v 0.0825543 mm] cnl_34_s1000 [weight 1, suction 1000 kPa, DEM e13217ee97c6be1d be17775ca188441a; RMSE tau 2.43218 kPa, v 0.0834172 mm]. Retention: van Genuchten a 0.124558 1/kPa, n 2.7106, m 0.631078 fitted to the DEM's degree of saturation (s kPa: S_r) 50: 0.039523 100: 0.0141892 200: 0.00444138 500: 0.000875013 1000: 0.0002422. Lab targets: none. Fitted: kappa_int 0.703809 +- 0.0527437 ; de_Gamma_s 0.0252082 +- 0.00250656 ; c_s 3.03012 +- 0.937668 kPa; h_b 1.51966 +- 0.124913 ; t_b 0.0815428 +- 0.00409267 ; not constrained by the data: none Other constants are the start model's. Report: calibration.md of the run."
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
unsaturated:
  kappa_int: 0.703809
  capillary_cohesion: 3.03012 kPa
  hardening_stiffening: 1.51966
  band_thickening: 0.0815428
  source: fitted by aspi calibrate where the provenance says so, else the start model's
fit:
  source: "aspi calibrate: asymptotic normal of the least-squares fit, sd from s^2 (J^T J)^-1 (none: not determined by the data); the values are this file's keys"
  parameters:
    - {name: kappa_int, key: unsaturated.kappa_int, value: 0.703809, sd: 0.0527437}
    - {name: de_Gamma_s, key: none, value: 0.0252082, sd: 0.00250656}
    - {name: c_s, key: unsaturated.capillary_cohesion, value: 3.03012 kPa, sd: 0.937668 kPa}
    - {name: h_b, key: unsaturated.hardening_stiffening, value: 1.51966, sd: 0.124913}
    - {name: t_b, key: unsaturated.band_thickening, value: 0.0815428, sd: 0.00409267}
  correlation:
    - [1, -0.1472, 0.9875, 0.1962, 0.2434]
    - [-0.1472, 1, -0.2136, -0.627, -0.6843]
    - [0.9875, -0.2136, 1, 0.1834, 0.2148]
    - [0.1962, -0.627, 0.1834, 1, 0.7776]
    - [0.2434, -0.6843, 0.2148, 0.7776, 1]
