# Thesis test R-34-A20 (cyclic Series I, dry Fujian sand at I_D 85 %): two-way displacement-
# controlled cycling of the 102 mm pipe with a rough turned steel surface (R_n 1.01) under 34 kPa:
# 10 cycles of amplitude 20 mm, each 0 -> +A -> -A -> 0 starting with a pull (the thesis's
# programme). aspi travels 800 mm in 0.02 mm steps.
kind: pullout
title: R-34-A20, rough turned steel pipe at 34 kPa, 10 cycles of 20 mm
interface: ../../models/interfaces/fujian_sand_rough.yaml
pipe: {diameter: 102 mm, wall_thickness: 4 mm, density: 7930 kg/m^3, ala_coating: rough_steel}
box: {nominal_pressure: 34 kPa}
suction: 0 kPa
protocol: {type: cyclic, amplitude: 20 mm, cycles: 10}
step: 0.02 mm
measured:
  degradation_factor: 0.32                # T_u/T_1 of Series I, rough (R_n 1.01)
  source: the thesis's pull-out programme (docs/theory.md section 10)
