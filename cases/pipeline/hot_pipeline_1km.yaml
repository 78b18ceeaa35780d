# A 1 km hot pipeline: NPS 12 steel line in dense sand, pressurised to 10 MPa and then heated
# 60 K above its tie-in temperature. The free ends expand into the soil; beyond the virtual
# anchor length (about N/T_u, here ~140 m from either end) the pipe is fully restrained and
# carries the axial force -EA (alpha dT - nu sigma_h / E) of docs/theory.md section 7. The axial
# soil law is the ALA (2001) bilinear spring: T_u from the cover's sigma_c = gamma H with K0 =
# 1 - sin(phi) and the fusion-bonded-epoxy coating factor f = 0.6, mobilised over 3 mm (dense
# sand). Lateral and vertical springs are ALA 2001 Appendix B bilinear springs for the same
# cover. Runs in a few seconds: aspi run cases/pipeline/hot_pipeline_1km.yaml --out runs/hot
kind: pipeline
title: 1 km hot pipeline in dense sand, +60 K and 10 MPa, ALA bilinear axial springs
pipe:
  diameter: 323.9 mm
  wall_thickness: 9.5 mm
  youngs_modulus: 207 GPa
  poisson_ratio: 0.3
  thermal_expansion: 11.7e-6 1/K
  density: 7850 kg/m^3
length: 1 km
element_size: 2 m
soil_zones:
  - from: 0 m
    cover: 1.2 m                # depth of the pipe centreline
    unit_weight: 18 kN/m^3      # effective unit weight of the backfill
    friction_angle: 36 deg
    axial:
      law: ala_bilinear
      coating: fusion_bonded_epoxy
      slip_displacement: 3 mm   # ALA 2001: 3 mm dense sand, 5 mm loose sand
    lateral:
      law: ala_bilinear
    vertical:
      law: ala_bilinear
loads:
  stages:
    - name: pressurise          # hoop stress pD/2t and its Poisson contraction come first
      pressure: 10 MPa
      steps: 5
    - name: heat                # pressure stays at 10 MPa; temperature rises to +60 K
      temperature_change: 60 K
      steps: 20
