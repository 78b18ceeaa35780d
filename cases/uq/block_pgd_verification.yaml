# Verification study (docs/uq.md, "Verification"): O'Rourke-Nordberg block PGD with a lognormal
# axial friction and a normal movement. t_u is proportional to the cover H (block_pgd_case.yaml),
# so a lognormal H is a lognormal t_u. The closed form eps = (t_u/EA) min(sqrt(delta EA/t_u),
# L/2) gives P(eps > limit) by quadrature; tests/process/uq_study_verify.cpp compares at 2,000
# samples.
kind: uq_study
title: Block PGD, lognormal friction and normal movement (O'Rourke-Nordberg verification)
case: block_pgd_case.yaml
sampling:
  method: monte_carlo
  samples: 2000
  seed: 7
inputs:
  - name: cover
    target: soil_zones[0].cover
    unit: m
    distribution: lognormal
    mean: 1.2 m
    sd: 0.3 m
  - name: movement
    target: loads.ground_movement.displacement
    unit: m
    distribution: normal
    mean: 0.08 m
    sd: 0.03 m
limits:
  tensile_strain: [0.0005, 0.0006]
  compressive_strain: [0.0006]
