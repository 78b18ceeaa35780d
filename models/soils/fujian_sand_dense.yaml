# Fujian medium sand, dry, compacted to I_D = 85 % (the thesis's pull-out and direct-shear sand).
kind: soil
name: Fujian medium sand, dense (I_D 85 %)
provenance: >
  Index properties, friction angles and unit weight: the thesis's laboratory data (docs/theory.md section 10) (thesis laboratory
  data). Shear-modulus law: docs/theory.md section 1 (Oztoprak & Bolton 2013, clean sand at 10 %
  interface strain). Critical-state line: judgement, see the comments below.
d50: 0.375 mm
specific_gravity: 2.68
e_max: 0.797
e_min: 0.526
relative_density: 0.85          # target I_D of the tests -> e_0 = 0.567
unit_weight: 17.0 kN/m^3        # dry unit weight of the placed sand
phi_peak: 39.6 deg              # direct shear, 17-100 kPa
phi_cs: 32.8 deg
# K0 is Jaky's 1 - sin(phi_peak) = 0.363; the measured mean initial contact pressure
# (12.6/22.5/37.5 kPa at 17/34/50 kPa) agrees with (1 + K0)/2 sigma_c within 10 %.
shear_modulus:
  A: 126                        # Oztoprak & Bolton at gamma = 10 %
  m: 1
  p_ref: 100 kPa
  G_ref: 100 kPa
  source: docs/theory.md section 1
critical_state:
  # Judgement: a clean rounded sand's critical void ratio at low stress sits just below e_max
  # (e_Gamma = 0.78 gives e_c = 0.77 at 25 kPa, i.e. psi_0 = -0.20 for I_D 85 %); lambda and xi
  # are the usual values for clean quartz sands (Li & Wang 1998 form). They are not fitted to
  # the pull-out tests.
  e_Gamma: 0.78
  lambda: 0.02
  xi: 0.7
