# Thesis test FBE-34 (Series I/II, dry Fujian sand at I_D 85 %): monotonic pull-out of the 102 mm
# steel pipe with a fusion-bonded epoxy (FBE) coating (R_n 0.01, 44.3 HRA) under a nominal
# pressure of 34 kPa at the pipe centre (docs/theory.md section 10). aspi pulls the pipe section 20 mm
# in 0.01 mm steps; the measured values are the thesis's. ALA 2001 baseline: fusion-bonded epoxy,
# f = 0.6. The thesis gives no individual peak for this pipe, only its critical displacement.
kind: pullout
title: FBE-34, FBE-coated pipe at 34 kPa, monotonic
interface: ../../models/interfaces/fujian_sand_fbe.yaml
pipe: {diameter: 102 mm, wall_thickness: 4 mm, density: 7930 kg/m^3, ala_coating: fusion_bonded_epoxy}
box: {nominal_pressure: 34 kPa}
suction: 0 kPa
protocol: {type: monotonic, displacement: 20 mm}
step: 0.01 mm
measured:
  critical_displacement: 1.85 mm          # Audibert-Nyman
  source: the thesis's pull-out programme (docs/theory.md section 10)
