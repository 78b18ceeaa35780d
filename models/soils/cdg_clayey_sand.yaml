# Completely decomposed granite (clayey sand, SC) compacted to 95 % relative compaction.
kind: soil
name: Completely decomposed granite (clayey sand), 95 % compaction
provenance: >
  Index properties, phi', void ratio, Oztoprak-Bolton coefficients and kappa: the thesis's
  laboratory data (docs/theory.md section 10). Retention curve: fitted to the thesis's measured (s, S_r)
  pairs by aspi's own van Genuchten fit (soil/van_genuchten_fit, Mualem m = 1 - 1/n), because
  the thesis's quoted a, n, m do not reproduce them. e_max, e_min, phi_cs and the critical-state
  line are judgement (see comments).
d50: 0.078 mm
specific_gravity: 2.60
plastic_limit: 22.7             # per cent, information only
liquid_limit: 32.8
void_ratio: 0.538               # 1691 kg/m^3 dry at G_s 2.60
# e_max and e_min are not measured for this soil; a well-graded clayey sand spans roughly
# 0.40-0.90. Only e_min matters to the model (densest state the band can compact to).
e_max: 0.90
e_min: 0.40
unit_weight: 19.4 kN/m^3        # bulk: 1691 kg/m^3 dry at the ~17 % compaction water content
phi_peak: 38 deg
phi_cs: 34 deg                  # judgement: 4 deg below peak, as for the Fujian sand (39.6/32.8 scaled)
# Suction lowers K0 (springline pressure) by at most 15.5 % on average (docs/theory.md section 10, at
# S_r 0.69): 0.155 / (1 - 0.69) = 0.5 per unit desaturation.
K0_unsaturated_drop: 0.5
shear_modulus:
  # The thesis's A = 6.113, M = 0.448 at 10 % strain. Read with p_ref = G_ref = 100 kPa they give
  # G_u = 0.12 MPa, which makes constrained dilation negligible and contradicts the thesis's own
  # statement that dilation carries 10-32 % of the suction gain. Read as G [MPa] =
  # A/(1+e)^3 (sigma' [kPa])^M they give 9.3 MPa at 70.2 kPa suction and reproduce the 32 % share
  # of P17W14: that is the reading adopted (judgement, flagged).
  A: 6.113
  m: 0.448
  p_ref: 1 kPa
  G_ref: 1 MPa
  kappa: 2                      # chi = S_r^2 for clayey and silty soils (docs/theory.md section 1)
  source: docs/theory.md sections 1 and 10
retention:
  a: 0.1554 1/kPa               # Mualem fit to (0, 1), (17.8, 0.833), (17.3, 0.837),
  n: 1.1415                     # (50.0, 0.745), (48.0, 0.760), (70.2, 0.692); worst residual
  m: 0.1240                     # 0.016 in S_r
  source: fit by aspi (tests/soil/van_genuchten_fit_verify.cpp)
critical_state:
  # Judgement from the saturated interface behaviour (docs/theory.md section 10): it dilates slightly
  # at 17-34 kPa and contracts at 100 kPa, so e_c crosses e_0 = 0.538 near 60 kPa:
  # e_Gamma - lambda (0.6)^xi = 0.538 with lambda 0.08, xi 0.7. Suction makes it dilate at all
  # stresses (50 kPa suction, S_r 0.745): the CSL rises by 0.5 (1 - S_r), i.e. 0.13 there.
  e_Gamma: 0.594
  lambda: 0.08
  xi: 0.7
  rise_with_desaturation: 0.5
