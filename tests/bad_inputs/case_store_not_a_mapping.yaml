# kind: case
# about: a store given as a bare number
# expect: stores[0] = 0.5
# expect: must be a mapping with keys mass_ratio, position, offset, gyration
wing:
  semispan: 6.096
  chord: 1.8288
  elastic_axis: 0.33
  mass_axis: 0.43
  mass: 35.71
  pitch_inertia: 8.64
  bending_stiffness: 9.77e6
  torsion_stiffness: 0.987e6
stores: [0.5]
