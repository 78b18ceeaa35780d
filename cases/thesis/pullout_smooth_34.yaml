# Thesis test Smooth-34 (Series I/II, dry Fujian sand at I_D 85 %): monotonic pull-out of the
# 102 mm steel pipe with a smooth raw seamless steel surface (R_n 0.04) under a nominal pressure
# of 34 kPa at the pipe centre (docs/theory.md section 10). aspi pulls the pipe section 20 mm in
# 0.01 mm steps; the measured values are the thesis's. ALA 2001 baseline: smooth steel, f = 0.7.
# The thesis tabulates no individual smooth peaks (only the ratio rough/smooth = 2.70-2.85), so
# peak_resistance is left out.
kind: pullout
title: Smooth-34, smooth steel pipe at 34 kPa, monotonic
interface: ../../models/interfaces/fujian_sand_smooth.yaml
pipe: {diameter: 102 mm, wall_thickness: 4 mm, density: 7930 kg/m^3, ala_coating: smooth_steel}
box: {nominal_pressure: 34 kPa}
suction: 0 kPa
protocol: {type: monotonic, displacement: 20 mm}
step: 0.01 mm
measured:
  critical_displacement: 0.77 mm          # Audibert-Nyman
  source: the thesis's pull-out programme (docs/theory.md section 10)
