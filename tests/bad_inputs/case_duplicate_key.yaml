# kind: case
# about: a key given twice (YAML would silently keep the last)
# expect: line 15: duplicate key 'sweep' at wing.sweep
# expect: give each key once
wing:
  semispan: 6.096
  chord: 1.8288
  elastic_axis: 0.33
  mass_axis: 0.43
  mass: 35.71
  pitch_inertia: 8.64
  bending_stiffness: 9.77e6
  torsion_stiffness: 0.987e6
  sweep: 10
  sweep: -10
