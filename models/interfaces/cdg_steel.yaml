# Clayey sand (CDG) against the turned steel pipe (R_n 1.02), saturated or unsaturated.
kind: interface
name: CDG clayey sand on turned steel (R_n 1.02)
provenance: >
  Interface strength c_int' = 7.7 kPa, delta' = 28.9 deg, kappa_int = 2.5: aspi's own joint
  least-squares fit of tau_f = c' + (sigma_net + S_r^kappa_int s) tan(delta') to the CNL interface
  direct-shear table of the thesis's laboratory data (docs/theory.md section 10) (16 cells, R^2 0.974, worst cell 6.9 kPa). The
  thesis's quoted fit (10.8 kPa, 24.8 deg) does not reproduce that table (R^2 0.93, worst cell
  9.8 kPa; tests/soil/bishop_verify.cpp), so it is not used.
  Surface: the intermediate turned pipe (R_max 0.08 mm). The CNS model constants are the Fujian
  sand's (judgement: no cyclic or dilation curves exist for this soil); the band thickness in
  d50 differs, see below.
soil: ../soils/cdg_clayey_sand.yaml
surface:
  name: turned steel (intermediate)
  R_max: 0.08 mm
  hardness_HRA: 59.0
  source: the thesis's laboratory data (docs/theory.md section 10) (R_n 1.02 in the clayey sand)
friction:
  delta_peak: 28.9 deg
  delta_cs: 27.0 deg            # judgement: marked softening appears only under suction
  source: joint fit to the thesis's interface table (see provenance)
unsaturated:
  kappa_int: 2.5
  source: the thesis's laboratory data (docs/theory.md section 10)
cns_model:
  k_t: 200 kPa/mm
  k_n: 400 kPa/mm
  n_e: 1.0
  h_hat: 6
  A_d: 1.0
  n_d: 2.0
  n_b: auto
  peak_reference_stress: 34 kPa
  c_alpha: 500 1/m
  A_z: 0.3
  c_zeta: 20000 1/m
  de_zeta: 0.18
  psi_formed: 0.05
  # Fine soil: a band of ~1-1.5 mm, i.e. 13-17 d50 at d50 = 0.078 mm (judgement).
  band_thickness_d50: {smooth: 6.5, rough: 17}
  unloading_ratio: 2.5
  cohesion: 7.7 kPa
