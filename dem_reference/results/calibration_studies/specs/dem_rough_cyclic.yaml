# Cyclic virtual tests (monotonic and cyclic, and CNS at suction): the rough
# reduced DEM box of dem_rough_pendular.yaml (R_n 1.01, about 725 particles of 1-2 mm) sheared
# two-way under CNS (34 kPa, 50 kPa/mm, the stiffness of the monotonic cns_34 test) with an
# amplitude of 1 mm for 5 cycles, dry and at 100 kPa suction (pendular Laplace-Young bridges,
# f_s = 100 as in dem_rough_pendular.yaml), two seeds each, together with the stored monotonic
# matrix of fujian_sand_rough.yaml (seeds 1 and 2), so that one set serves both.
#
# The start model is the pendular set (models/interfaces/fujian_sand_rough_dem_pendular.yaml: the
# dry DEM set with the suction constants, which are kept). Fitted: the cyclic constants (c_alpha,
# A_z, c_zeta, de_zeta, psi_formed) and the monotonic ones the cycles depend on (A_d, n_d, t_s,
# h_hat). Fitting the cyclic constants alone leaves the first cycles ratcheting to 0.75 mm of
# dilation where the DEM dilates about 0.25 mm on every half-cycle and contracts back on each
# reversal (on the cyclic tests alone: cost 1.35, against 0.066 with the monotonic constants
# free too).
# The DEM cycles degrade little (loading peaks 54 to 45 kPa dry, 77 to 70 kPa wet over 5 cycles);
# the set's result against them is in models/README.md.
kind: calibration
name: dem_rough_cyclic
title: Rough reduced DEM box, monotonic and two-way CNS cycles of 1 mm, dry and at 100 kPa suction
start_model: ../../../../models/interfaces/fujian_sand_rough_dem_pendular.yaml
model_out: ../interfaces/fujian_sand_rough_dem_cyclic.yaml
dem:
  specimen: {length: 17.01 mm, width: 12.76 mm, height: 10 mm, d_min: 1 mm, d_max: 2 mm, porosity: 0.40}
  soil:
    density: 2650 kg/m^3
    kn_over_r: 60 MPa
    ks_over_kn: 0.3
    friction: 22 deg
    rolling_stiffness: 0.8
    rolling_strength: 0.8
  surface:
    sphere_diameter: 4.5 mm
    roughness: 1.01
    material: {kn_over_r: 300 MPa, friction: 20 deg, rolling_stiffness: 0.7, rolling_strength: 0.8}
  loading: {velocity: 50 mm/s, displacement: 6 mm}
  seeds: [1, 2]
  history_every: 500
  capillary: {model: laplace_young, surface_tension: 0.073 N/m, contact_angle: 0 deg, f_s: 100}
tests:
  - {name: cnl_17, control: cnl, normal_stress: 17 kPa}
  - {name: cnl_34, control: cnl, normal_stress: 34 kPa}
  - {name: cnl_50, control: cnl, normal_stress: 50 kPa}
  - {name: cns_34, control: cns, normal_stress: 34 kPa, cns_stiffness: 50 kPa/mm}
  - {name: cns_34_cyc, control: cns, normal_stress: 34 kPa, cns_stiffness: 50 kPa/mm, cycles: 5, amplitude: 1 mm}
  - {name: cns_34_cyc_s100, control: cns, normal_stress: 34 kPa, cns_stiffness: 50 kPa/mm, cycles: 5, amplitude: 1 mm, suction: 100 kPa}
fit:
  parameters:
    - {name: c_alpha, start: 500 1/m, min: 10 1/m, max: 100000 1/m}
    - {name: A_z, start: 0.3, min: 0.01, max: 3}
    - {name: c_zeta, start: 20000 1/m, min: 100 1/m, max: 1000000 1/m}
    - {name: de_zeta, start: 0.18, min: 0.005, max: 0.5}
    - {name: A_d, start: 0.29, min: 0.02, max: 10}
    - {name: n_d, start: 10, min: 0.05, max: 30}
    - {name: band_thickness, start: 12.9 mm, min: 0.5 mm, max: 50 mm}
    - {name: h_hat, start: 59, min: 1, max: 1000}
    - {name: psi_formed, start: 0.05, min: 0.005, max: 0.5}
  curves:
    shear_stress: {weight: 1.0}
    dilation: {weight: 0.5}
    normal_stress: {weight: 0.5}
  points: 100
  starts: 3
  max_iterations: 60
  model_step: 0.01 mm
