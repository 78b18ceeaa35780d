# The pipeline of the block-PGD verification study (block_pgd_verification.yaml): a 640 m pipe,
# a 300 m block sliding along its axis, ALA bilinear axial springs with a 0.1 mm slip
# displacement, close to the rigid-plastic friction of O'Rourke & Nordberg (1992). With K0
# given, T_u = pi D H gamma (1 + K0)/2 tan(f phi) (ALA 2001) is proportional to the cover H.
# 2 m elements: a sample in about 50 Newton iterations on 320 elements; the element strain lies
# about 0.6 h t_u/EA below the peak at the block's edge where the movement governs (-1 % at
# 40 mm), exact where the block length governs.
kind: pipeline
title: 640 m pipe across a 300 m longitudinal block, near rigid-plastic axial friction
pipe:
  diameter: 323.9 mm
  wall_thickness: 9.5 mm
  youngs_modulus: 207 GPa
  poisson_ratio: 0.3
  thermal_expansion: 11.7e-6 1/K
  density: 7850 kg/m^3
length: 640 m
element_size: 2 m
ends:
  start: free
  end: free
soil_zones:
  - from: 0 m
    cover: 1.2 m
    unit_weight: 18 kN/m^3
    friction_angle: 36 deg
    axial:
      law: ala_bilinear
      coating: fusion_bonded_epoxy
      slip_displacement: 0.1 mm
      K0: 0.5
    lateral:
      law: ala_bilinear
    vertical:
      law: ala_bilinear
loads:
  ground_movement:
    type: longitudinal_block
    start: 170 m
    length: 300 m
    displacement: 0.08 m
  stages:
    - name: slide
      ground_factor: 1
      steps: 1
