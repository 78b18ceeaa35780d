# A longitudinal landslide across a 1 km pipeline, unsaturated clayey sand cover (compare
# landslide_1km_dry_sand.yaml: same line, same slide, dry dense sand).
# A 200 m block of ground between chainage 400 m and 600 m slides 0.3 m along the pipe axis
# (block pattern, docs/theory.md section 7). The cover is compacted completely decomposed granite
# (clayey sand) above the water table, held at 50 kPa matric suction. The axial soil law is the
# interface model of that clayey sand on turned steel (models/interfaces/cdg_steel.yaml) through
# its hybrid pipe section: suction adds S_r^kappa_int s to the net normal stress on the
# interface and makes the band dilate, so the axial resistance per metre is well above the dry
# sand's at the same cover, the pipe is dragged over a shorter length and the peak strains at
# the head scarp and the toe are higher (for delta < delta_cr, eps_max ~ sqrt(delta t_u/(E A))).
# Lateral and vertical springs are ALA 2001 bilinear springs for phi' = 38 deg (ALA has no
# suction term: the transverse springs are the same kind as the dry case's).
# Runs in seconds: aspi run cases/pipeline/landslide_1km_unsaturated_clayey_sand.yaml --out runs/landslide_cdg
kind: pipeline
title: 1 km pipeline across a 200 m longitudinal landslide, unsaturated clayey sand (50 kPa suction)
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
    unit_weight: 19.4 kN/m^3    # bulk unit weight of the compacted clayey sand
    friction_angle: 38 deg      # peak phi' of the clayey sand (ALA transverse springs)
    axial:
      law: interface
      model: ../../models/interfaces/cdg_steel.yaml
      suction: 50 kPa           # matric suction u_a - u_w in the cover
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
