# A longitudinal landslide across a 1 km pipeline, dry sand cover (compare
# landslide_1km_unsaturated_clayey_sand.yaml: same line, same slide, unsaturated clayey sand).
# A 200 m block of ground between chainage 400 m and 600 m slides 0.3 m along the pipe axis
# (block pattern of permanent ground deformation, docs/theory.md section 7). The pipe is stretched
# behind the block's trailing edge (head scarp, x = 400 m) and compressed ahead of its leading
# edge (toe, x = 600 m). The axial soil law along the whole line is the interface model of dense
# dry Fujian sand on the rough (turned steel) surface, through its hybrid pipe section (five
# circumferential points, CNS stiffness 4G/D, sigma_c = gamma H at the cover), so the axial
# resistance follows the dilatant peak and softening of the interface instead of a bilinear
# spring. Lateral and vertical springs are ALA 2001 bilinear springs for the cover.
# With O'Rourke-Nordberg's closed form for a rigid-plastic interface the strain is limited by
# the ground movement when delta < t_u L^2/(4 E A) (about 0.6 m here), so eps_max is near
# sqrt(delta t_u/(E A)) with t_u the interface's mobilised resistance.
# Runs in seconds: aspi run cases/pipeline/landslide_1km_dry_sand.yaml --out runs/landslide_sand
kind: pipeline
title: 1 km pipeline across a 200 m longitudinal landslide, dry dense sand, rough interface
pipe:
  diameter: 323.9 mm
  wall_thickness: 9.5 mm
  youngs_modulus: 207 GPa
  poisson_ratio: 0.3
  thermal_expansion: 11.7e-6 1/K
  density: 7850 kg/m^3
length: 1 km
element_size: 5 m
soil_zones:
  - from: 0 m
    cover: 1.2 m
    unit_weight: 17 kN/m^3      # the dense sand of the interface model
    friction_angle: 39.6 deg    # ALA transverse charts stop at 45 deg
    axial:
      law: interface
      model: ../../models/interfaces/fujian_sand_rough.yaml
    lateral:
      law: ala_bilinear
    vertical:
      law: ala_bilinear
loads:
  ground_movement:
    type: longitudinal_block
    start: 400 m                # upslope edge of the slide (head scarp)
    length: 200 m
    displacement: 0.3 m         # movement of the block along +x
  stages:
    - name: slide
      ground_factor: 1
      steps: 30
