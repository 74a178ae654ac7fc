# kind: case
# about: theta_0 = 0, which theta_eff/theta_0 divides by
# expect: static.rigid_angle = 0
# expect: nonzero number in [-30, 30]
wing:
  semispan: 6.096
  chord: 1.8288
  elastic_axis: 0.33
  mass_axis: 0.43
  mass: 35.71
  pitch_inertia: 8.64
  bending_stiffness: 9.77e6
  torsion_stiffness: 0.987e6
static:
  rigid_angle: 0
