# Thesis test Intermediate-34 (Series I/II, dry Fujian sand at I_D 85 %): monotonic pull-out of
# the 102 mm steel pipe with an intermediate turned steel surface (R_n 0.21) under a nominal
# pressure of 34 kPa at the pipe centre (docs/theory.md section 10). aspi pulls the pipe section 20 mm
# in 0.01 mm steps; the measured values are the thesis's. ALA 2001 baseline: rough steel, f = 0.8.
# The thesis gives no individual peak for this pipe, only its critical displacement.
kind: pullout
title: Intermediate-34, intermediate turned steel pipe at 34 kPa, monotonic
interface: ../../models/interfaces/fujian_sand_intermediate.yaml
pipe: {diameter: 102 mm, wall_thickness: 4 mm, density: 7930 kg/m^3, ala_coating: rough_steel}
box: {nominal_pressure: 34 kPa}
suction: 0 kPa
protocol: {type: monotonic, displacement: 20 mm}
step: 0.01 mm
measured:
  critical_displacement: 1.7 mm          # Audibert-Nyman
  source: the thesis's pull-out programme (docs/theory.md section 10)
