# The landslide of ../pipeline/landslide_1km_dry_sand.yaml (a 200 m block sliding 0.3 m along a
# 1 km pipe, rough interface of dense Fujian sand) with three sources of uncertainty:
# - the interface model's constants delta_cs, h_hat and A_d (models/interfaces/fujian_sand_rough.yaml)
#   drawn from a normal around the model's values, truncated to the calibration bounds. The
#   hand-calibrated rough set carries no fit covariance; the standard deviations are those of the
#   DEM fit of the same surface (models/interfaces/fujian_sand_rough_dem.yaml, provenance:
#   delta_cs +- 0.25 deg, h_hat +- 3.9 %, A_d +- 1.8 %), taken relative for h_hat and A_d, and
#   so are the correlations (that file's `fit.correlation`: delta_cs-h_hat -0.055, delta_cs-A_d
#   +0.84, h_hat-A_d -0.20). A study of the DEM set itself gives `correlation: from_model` and
#   leaves out `sd` (docs/uq.md).
# - the cover along the line: a normal field (1.2 m, sd 0.1 m) with an exponential correlation
#   of 50 m correlation length, on 25 m segments;
# - the slide's movement: lognormal, mean 0.3 m, sd 0.1 m.
# The result: the distribution of the largest tensile strain and P(eps_t > 2 %) (docs/uq.md).
# Runs as: mpiexec -n 2 aspi uq cases/uq/landslide_1km_rough_interface.yaml --out runs/uq_landslide
kind: uq_study
title: 1 km landslide, rough interface constants, variable cover and movement
case: ../pipeline/landslide_1km_dry_sand.yaml
sampling:
  method: latin_hypercube
  samples: 200
  seed: 2024
inputs:
  - name: movement
    target: loads.ground_movement.displacement
    unit: m
    distribution: lognormal
    mean: 0.3 m
    sd: 0.1 m
interface_parameters:
  - zones: [0]
    parameters:
      - {name: delta_cs, key: friction.delta_cs, unit: deg, sd: 0.25 deg, lower: 30 deg, upper: 37 deg}
      - {name: h_hat, key: cns_model.h_hat, sd: 0.23, lower: 1, upper: 200}
      - {name: A_d, key: cns_model.A_d, sd: 0.018, lower: 0.1, upper: 2}
    correlation:
      - [1, -0.05452, 0.8413]
      - [-0.05452, 1, -0.196]
      - [0.8413, -0.196, 1]
fields:
  - name: cover
    zone: 0
    key: cover
    unit: m
    distribution: truncated_normal
    mu: 1.2 m
    sigma: 0.1 m
    lower: 0.6 m
    covariance: exponential
    correlation_length: 50 m
    segment_length: 25 m
limits:
  tensile_strain: [0.02, 0.005]
  compressive_strain: [0.005]
