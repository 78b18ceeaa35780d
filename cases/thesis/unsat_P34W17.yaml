# Thesis test P34W17 (compacted clayey sand CDG, target water content 17.0 %): monotonic pull-out
# of the 102 mm turned steel pipe (R_n 1.02 in this soil) under a nominal net pressure of 34 kPa,
# unsaturated at a mean suction of 17.3 kPa (docs/theory.md section 10). aspi pulls 20 mm in 0.01 mm
# steps at constant suction. u_c, dgamma and psi_max are the thesis's inputs to its closed form
# (Eq. 6-4); degree_of_saturation is S_r measured after the test. ALA 2001 baseline: c_u = 0
# (drained, as in the thesis), rough steel f = 0.8. The thesis gives no individual peak for this
# test.
kind: pullout
title: P34W17, turned steel pipe in clayey sand at 34 kPa, s = 17.3 kPa, monotonic
interface: ../../models/interfaces/cdg_steel.yaml
pipe: {diameter: 102 mm, wall_thickness: 4 mm, density: 7930 kg/m^3, ala_coating: rough_steel}
box: {nominal_pressure: 34 kPa}              # net vertical pressure at the pipe centre
suction: 17.3 kPa                            # mean measured suction
protocol: {type: monotonic, displacement: 20 mm}
step: 0.01 mm
measured:
  critical_displacement: 0.44 mm
  dgamma: 0.05 kN/m^3
  psi_max: 5.71 deg
  degree_of_saturation: 0.837
  source: the thesis's pull-out programme (docs/theory.md section 10)
