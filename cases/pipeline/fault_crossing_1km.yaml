# A strike-slip fault crossing: a 1 km NPS 16 gas line crosses a fault at chainage 500 m at
# beta = 60 deg to the fault trace; the far side moves 1.0 m along the trace (axial component
# Delta cos(beta) = 0.5 m, pulling the pipe into tension; lateral Delta sin(beta) = 0.87 m) plus
# 0.1 m of dip-slip uplift, spread linearly over a 2 m wide fault zone (loads.ground_movement,
# type fault_crossing). The pipe is pressurised to 7 MPa first. Axial: ALA 2001 bilinear springs
# (loose sand, 5 mm); lateral and vertical: ALA 2001 hyperbolic springs. 0.5 m elements over the
# whole line resolve the bending near the fault (1/beta of the lateral Winkler beam ~ 3 m).
# Newmark and Hall (1975) estimate eps = Delta cos(b)/(2 L_a) + 0.5 (Delta sin(b)/(2 L_a))^2
# (docs/theory.md section 7) with L_a the anchor length of the axial friction.
# Geometry and steel: corotational beams, `geometry: corotational`, so the lateral offset
# builds membrane tension (the second Newmark-Hall term) whatever the rotations; the chords
# here turn by 0.095 rad at most, so the moderate-rotation element (`geometry: nonlinear`)
# gives the same forces and strains within 0.5 % in a third of the time. API 5L X65 steel,
# bilinear (448 MPa yield, 531 MPa ultimate), integrated over fibres so that tension and bending
# interact past yield. Without those two keys the case runs the small-displacement elastic beam:
# the lateral offset then bends the pipe but builds no membrane tension, and the von Mises
# stress passes yield unchecked.
# Runs in about 30 s: aspi run cases/pipeline/fault_crossing_1km.yaml --out runs/fault
kind: pipeline
title: 1 km gas line across a strike-slip fault, 1 m offset at 60 deg, 0.1 m uplift
pipe:
  diameter: 406.4 mm
  wall_thickness: 9.5 mm
  youngs_modulus: 207 GPa
  poisson_ratio: 0.3
  thermal_expansion: 11.7e-6 1/K
  density: 7850 kg/m^3
  steel: {law: bilinear, yield_strength: 448 MPa, ultimate_strength: 531 MPa}   # X65
length: 1 km
element_size: 0.5 m
geometry: corotational
soil_zones:
  - from: 0 m
    cover: 1.3 m
    unit_weight: 18 kN/m^3
    friction_angle: 32 deg      # loose to medium sand backfill
    axial:
      law: ala_bilinear
      coating: fusion_bonded_epoxy
      slip_displacement: 5 mm   # ALA 2001: loose sand
    lateral:
      law: ala_hyperbolic
    vertical:
      law: ala_hyperbolic
loads:
  ground_movement:
    type: fault_crossing
    chainage: 500 m             # where the fault trace crosses the pipe
    offset: 1.0 m               # slip along the fault trace
    crossing_angle: 60 deg      # beta, between the pipe axis and the fault trace
    width: 2 m                  # the offset is spread over the fault zone
    vertical_offset: 0.1 m      # dip-slip component, far side up
  stages:
    - name: pressurise
      pressure: 7 MPa
      steps: 2
    - name: fault rupture
      ground_factor: 1
      steps: 20
