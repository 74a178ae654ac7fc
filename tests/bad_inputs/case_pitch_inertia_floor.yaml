# kind: case
# about: pitch inertia below m d^2 (negative inertia about the centre of mass)
# expect: wing.pitch_inertia = 1
# expect: must exceed mass * ((mass_axis - elastic_axis) * chord)^2 = 1.19432 kg m^2/m
wing:
  semispan: 6.096
  chord: 1.8288
  elastic_axis: 0.33
  mass_axis: 0.43
  mass: 35.71
  pitch_inertia: 1.0
  bending_stiffness: 9.77e6
  torsion_stiffness: 0.987e6
