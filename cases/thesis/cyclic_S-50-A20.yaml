# Thesis test S-50-A20 (cyclic Series I, dry Fujian sand at I_D 85 %): two-way displacement-
# controlled cycling of the 102 mm pipe with a smooth raw seamless steel surface (R_n 0.04) under
# 50 kPa: 5 cycles of amplitude 20 mm, each 0 -> +A -> -A -> 0 starting with a pull (the thesis's
# programme). aspi travels 400 mm in 0.02 mm steps.
kind: pullout
title: S-50-A20, smooth steel pipe at 50 kPa, 5 cycles of 20 mm
interface: ../../models/interfaces/fujian_sand_smooth.yaml
pipe: {diameter: 102 mm, wall_thickness: 4 mm, density: 7930 kg/m^3, ala_coating: smooth_steel}
box: {nominal_pressure: 50 kPa}
suction: 0 kPa
protocol: {type: cyclic, amplitude: 20 mm, cycles: 5}
step: 0.02 mm
measured:
  degradation_factor: 0.62                # T_u/T_1 of Series I, smooth (R_n 0.04)
  source: the thesis's pull-out programme (docs/theory.md section 10)
