# Thesis test S-34-A5 (cyclic Series II, dry Fujian sand at I_D 85 %): two-way displacement-
# controlled cycling of the 102 mm pipe with a smooth raw seamless steel surface (R_n 0.04) under
# 34 kPa: 20 cycles of amplitude 5 mm, each 0 -> +A -> -A -> 0 starting with a pull, then a 20 mm
# post-cyclic pull-out (docs/theory.md section 10). aspi travels 420 mm in 0.02 mm steps. The thesis
# reports T_p/T_1 below 1 after cycles of 5 mm and more, without a number.
kind: pullout
title: S-34-A5, smooth steel pipe at 34 kPa, 20 cycles of 5 mm then a 20 mm pull-out
interface: ../../models/interfaces/fujian_sand_smooth.yaml
pipe: {diameter: 102 mm, wall_thickness: 4 mm, density: 7930 kg/m^3, ala_coating: smooth_steel}
box: {nominal_pressure: 34 kPa}
suction: 0 kPa
protocol: {type: cyclic, amplitude: 5 mm, cycles: 20, post_cyclic_displacement: 20 mm}
step: 0.02 mm
