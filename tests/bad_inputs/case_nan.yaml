# kind: case
# about: YAML .nan
# expect: wing.mass = nan
# expect: must be finite
# expect: a number in (0, 1e+06]
wing:
  semispan: 6.096
  chord: 1.8288
  elastic_axis: 0.33
  mass_axis: 0.43
  mass: .nan
  pitch_inertia: 8.64
  bending_stiffness: 9.77e6
  torsion_stiffness: 0.987e6
