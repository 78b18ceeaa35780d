# Suction in the virtual laboratory (suction-controlled capillary bridges): the rough reduced DEM box of
# fujian_sand_rough.yaml (R_n 1.01, 17.01 x 12.76 x 10 mm, about 725 particles of 1-2 mm) sheared
# under CNL 34 kPa dry and at suctions of 50 to 1000 kPa, with suction-controlled Laplace-Young
# bridges (pendular regime, docs/theory.md section 8).
#
# Capillary scale: by the scaling law (docs/theory.md section 8) the DEM's surface tension is the
# prototype liquid's times the particle-size scale f_s. The 1-2 mm particles are zone A of the
# thesis's clayey-sand DEM (0.01-0.02 mm at f_s = 100, gamma_t = 0.073 f_s N/m), so f_s = 100 here:
# the capillary stress and the degree of saturation are those of a 0.01-0.02 mm soil. At the sand's
# f_s = 4 (0.25-0.5 mm) the bridges would add, by the same law (capillary stress ~ gamma_t / d),
# about 0.4 kPa of capillary stress (the 8-10 kPa measured here times 4/100; not run), about 1 %
# of 34 kPa and below the seed scatter: no trend to calibrate.
# DEM results (two seeds, tau referred to 34 kPa): peak 38 kPa dry, 56 kPa at 50 kPa suction,
# then falling to 50 kPa at 1000 kPa; critical 25 kPa dry, 35-41 kPa wet; S_r 4 % at 50 kPa to
# 0.024 % at 1000 kPa. As the bridges shrink the curves grow lower, broader and longer-dilating.
# The model keeps the DEM's lengths (length_scale 1, as fujian_sand_rough.yaml), so the start model
# is that spec's fitted dry set and only the suction constants are fitted here: the retention curve
# from the DEM's own degree of saturation (fit.retention: dem), then on the whole curves kappa_int
# (chi_int = S_r^kappa_int), de_Gamma_s (CSL rise with desaturation) and the pendular bridges'
# c_s (capillary cohesion c_s (1 - S_r)), h_b (hardening h_hat (1 + h_b (1 - S_r))) and t_b (band
# thickness t_s S_r^(-t_b)). The model follows the rise from dry and the fall at high suction (by
# half: 2.8 of the DEM's 5.9 kPa): see tests/calibration/calibration_suction_validate.cpp.
# The fitted model is models/interfaces/fujian_sand_rough_dem_pendular.yaml.
# Suctions: below about 50 kPa the bridges of these particles (s R / gamma_t ~ 5) leave the
# pendular regime (S_r above ~15 %); 1000 kPa is the issue's upper end. Two seeds per level (the
# dry level reuses seeds 1 and 2 of fujian_sand_rough.yaml's stored cnl_34).
kind: calibration
name: dem_rough_pendular
title: Rough reduced DEM box at 34 kPa, pendular capillary bridges at 0-1000 kPa suction
start_model: ../../models/interfaces/fujian_sand_rough_dem.yaml
model_out: ../../models/interfaces/fujian_sand_rough_dem_pendular.yaml
dem:
  specimen: {length: 17.01 mm, width: 12.76 mm, height: 10 mm, d_min: 1 mm, d_max: 2 mm, porosity: 0.40}
  soil:                      # docs/theory.md section 8, soil column (the clayey-sand DEM has the same)
    density: 2650 kg/m^3
    kn_over_r: 60 MPa
    ks_over_kn: 0.3
    friction: 22 deg
    rolling_stiffness: 0.8
    rolling_strength: 0.8
  surface:
    sphere_diameter: 4.5 mm
    roughness: 1.01          # as fujian_sand_rough.yaml
    material: {kn_over_r: 300 MPa, friction: 20 deg, rolling_stiffness: 0.7, rolling_strength: 0.8}
  loading: {velocity: 50 mm/s, displacement: 6 mm}
  seeds: [1, 2]
  history_every: 500
  capillary: {model: laplace_young, surface_tension: 0.073 N/m, contact_angle: 0 deg, f_s: 100}
tests:
  - {name: cnl_34, control: cnl, normal_stress: 34 kPa}
  - {name: cnl_34_s50, control: cnl, normal_stress: 34 kPa, suction: 50 kPa}
  - {name: cnl_34_s100, control: cnl, normal_stress: 34 kPa, suction: 100 kPa}
  - {name: cnl_34_s200, control: cnl, normal_stress: 34 kPa, suction: 200 kPa}
  - {name: cnl_34_s500, control: cnl, normal_stress: 34 kPa, suction: 500 kPa}
  - {name: cnl_34_s1000, control: cnl, normal_stress: 34 kPa, suction: 1000 kPa}
fit:
  retention: dem
  parameters:
    - {name: kappa_int, start: 0.55, min: 0.02, max: 5}
    - {name: de_Gamma_s, start: 0.05, min: 0, max: 0.5}
    - {name: c_s, start: 2 kPa, min: 0 kPa, max: 20 kPa}
    - {name: h_b, start: 2, min: 0, max: 20}
    - {name: t_b, start: 0.1, min: 0, max: 1}
  curves:
    shear_stress: {weight: 1.0}
    dilation: {weight: 0.5}
  points: 60
  starts: 3
  max_iterations: 60
  model_step: 0.01 mm
