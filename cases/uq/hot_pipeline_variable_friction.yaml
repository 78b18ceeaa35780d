# The hot pipeline of ../pipeline/hot_pipeline_1km.yaml (1 km, +60 K and 10 MPa, ALA bilinear
# axial springs in dense sand) with the soil's friction angle varying along the line and an
# uncertain operating temperature:
# - friction angle: a lognormal field (mean 36 deg, sd 2 deg) with an exponential correlation of
#   100 m correlation length, on 20 m segments (the ALA axial capacity follows tan(f phi) and
#   Jaky's K0 = 1 - sin(phi));
# - temperature rise of the heat stage: normal, 60 K, sd 5 K.
# The result: the distributions of the restrained axial force (max_abs_axial_force_kN) and of
# the end expansion (max_end_displacement_mm) (docs/uq.md).
# Runs as: mpiexec -n 2 aspi uq cases/uq/hot_pipeline_variable_friction.yaml --out runs/uq_hot
kind: uq_study
title: 1 km hot pipeline, friction angle varying along the line, uncertain temperature
case: ../pipeline/hot_pipeline_1km.yaml
sampling:
  method: latin_hypercube
  samples: 200
  seed: 11
inputs:
  - name: temperature_rise
    target: loads.stages[1].temperature_change
    unit: K
    distribution: normal
    mean: 60 K
    sd: 5 K
fields:
  - name: friction_angle
    zone: 0
    key: friction_angle
    unit: deg
    distribution: lognormal
    mean: 36 deg
    sd: 2 deg
    covariance: exponential
    correlation_length: 100 m
    segment_length: 20 m
limits:
  compressive_strain: [0.002]
