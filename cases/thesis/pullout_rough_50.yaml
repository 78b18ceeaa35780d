# Thesis test Rough-50 (Series I/II, dry Fujian sand at I_D 85 %): monotonic pull-out of the
# 102 mm steel pipe with a rough turned steel surface (R_n 1.01) under a nominal pressure of
# 50 kPa at the pipe centre (docs/theory.md section 10). aspi pulls the pipe section 20 mm in 0.01 mm
# steps; the measured values are the thesis's. ALA 2001 baseline: rough steel, f = 0.8.
kind: pullout
title: Rough-50, rough turned steel pipe at 50 kPa, monotonic
interface: ../../models/interfaces/fujian_sand_rough.yaml
pipe: {diameter: 102 mm, wall_thickness: 4 mm, density: 7930 kg/m^3, ala_coating: rough_steel}
box: {nominal_pressure: 50 kPa}
suction: 0 kPa
protocol: {type: monotonic, displacement: 20 mm}
step: 0.01 mm
measured:
  peak_resistance: 14.02 kN/m
  critical_displacement: 2.85 mm          # Audibert-Nyman
  peak_displacement: 5 mm                 # 'reaches its peak near 5 mm'
  source: the thesis's pull-out programme (docs/theory.md section 10)
