# kind: case
# about: one store given as a mapping, not a list
# expect: stores = {'mass_ratio': 0.5, 'position': 0.5}
# expect: must be a list of stores
wing:
  semispan: 6.096
  chord: 1.8288
  elastic_axis: 0.33
  mass_axis: 0.43
  mass: 35.71
  pitch_inertia: 8.64
  bending_stiffness: 9.77e6
  torsion_stiffness: 0.987e6
stores:
  mass_ratio: 0.5
  position: 0.5
