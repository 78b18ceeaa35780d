# Dense Fujian sand against the epoxy asphalt (EA) pipe surface: CNS interface model parameters.
kind: interface
name: Fujian sand on epoxy asphalt (EA)
provenance: >
  Surface roughness and hardness, and the interface friction angles: the thesis's laboratory data (docs/theory.md section 10)
  (interface direct shear, 17-100 kPa). The CNS model constants under cns_model are shared by
  every Fujian-sand surface (see ../interfaces/README.md for how each was chosen); only the
  surface, its friction angles and what follows from its roughness differ.
soil: ../soils/fujian_sand_dense.yaml
surface:
  name: epoxy asphalt (EA)
  R_max: 0.003 mm
  hardness_HRA: 32.6
  source: the thesis's table of pipe surfaces (docs/theory.md section 10)
friction:
  delta_peak: 36.8 deg
  delta_cs: 33.8 deg
  source: the thesis's interface direct shear (peak / critical)
cns_model:
  k_t: 200 kPa/mm               # elastic shear stiffness at p_a (judgement, see README)
  k_n: 400 kPa/mm               # elastic normal stiffness of the band at p_a
  n_e: 1.0
  h_hat: 6                    # plastic modulus h = h_hat / t_s
  A_d: 1.0
  n_d: 2.0
  n_b: auto                     # solved so that CNL direct shear at 34 kPa peaks at delta_peak
  peak_reference_stress: 34 kPa
  c_alpha: 500 1/m
  A_z: 0.3
  c_zeta: 20000 1/m
  de_zeta: 0.18
  psi_formed: 0.05
  band_thickness_d50: {smooth: 7, rough: 18}
  unloading_ratio: 2.5
