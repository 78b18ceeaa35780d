# A 2 km hot oil line through 100 start-up/shut-down cycles: NPS 12 steel pipe in dense sand,
# pressurised to 10 MPa once, then heated from its tie-in temperature to +60 K and cooled back
# 100 times (generated cycles, loads.history.cycles). The free ends expand into the soil over
# the virtual anchor length L_a = F_r/T_u (about 140 m here) and the middle 1.7 km is fully
# restrained at N = -A (E alpha dT - nu sigma_h). On the first cool-down the friction reverses
# over half of L_a and leaves a residual tension near the ends (peak F_r/2 at L_a/2 for
# rigid-plastic friction, docs/theory.md section 7); with symmetric ends, no slope and no end
# tension, every later cycle repeats the first: the line shakes down (no walking), which the
# per-cycle envelopes of the summary show. The axial law is the TzSimple1 type 2 (Mosher 1984)
# t-z spring with t_ult the ALA 2001 T_u of the cover (fusion-bonded epoxy, f = 0.6) and z50 =
# 1.5 mm, so unloading follows its cyclic rule; lateral and vertical springs are ALA 2001
# hyperbolic springs (Masing unloading). 100 cycles x (5 + 5) increments = 1000 steps.
# Runs in well under a minute:
#   aspi run cases/pipeline/hot_pipeline_2km_cycles.yaml --out runs/hot_cycles
kind: pipeline
title: 2 km hot pipeline, 100 start-up/shut-down cycles to +60 K at 10 MPa, TzSimple1 axial
pipe:
  diameter: 323.9 mm
  wall_thickness: 9.5 mm
  youngs_modulus: 207 GPa
  poisson_ratio: 0.3
  thermal_expansion: 11.7e-6 1/K
  density: 7850 kg/m^3
length: 2 km
element_size: 5 m
soil_zones:
  - from: 0 m
    cover: 1.2 m                # depth of the pipe centreline
    unit_weight: 18 kN/m^3      # effective unit weight of the backfill
    friction_angle: 36 deg
    axial:
      law: tz_simple1
      type: 2                   # Mosher (1984) sand shape
      coating: fusion_bonded_epoxy   # t_ult = ALA 2001 T_u of the cover
      z50: 1.5 mm               # half of T_u mobilised at 1.5 mm (dense sand)
    lateral:
      law: ala_hyperbolic
    vertical:
      law: ala_hyperbolic
loads:
  stages:
    - name: pressurise          # hydrotest-like first pressurisation, held through the cycles
      pressure: 10 MPa
      steps: 2
  history:
    cycles:
      count: 100
      temperature_low: 0 K      # shut-down: back to the tie-in temperature
      temperature_high: 60 K    # operation
      steps_heat: 5
      steps_cool: 5
