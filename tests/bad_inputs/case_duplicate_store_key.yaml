# kind: case
# about: a key given twice inside the second store
# expect: line 15: duplicate key 'position' at stores[1].position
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
  - {mass_ratio: 0.5, position: 0.5}
  - {mass_ratio: 0.2, position: 0.9, position: 0.8}
