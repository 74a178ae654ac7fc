# kind: case
# about: a tip-store c.g. six chords aft
# expect: tip_store.offset = 6
# expect: must be a number in [-5, 5]
wing:
  semispan: 6.096
  chord: 1.8288
  elastic_axis: 0.33
  mass_axis: 0.43
  mass: 35.71
  pitch_inertia: 8.64
  bending_stiffness: 9.77e6
  torsion_stiffness: 0.987e6
tip_store:
  mass_ratio: 0.2
  offset: 6
