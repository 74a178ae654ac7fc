# kind: case
# about: an unclosed flow list
# expect: case_bad_syntax.yaml: not valid YAML at line 15
# expect: expected ',' or ']'
wing:
  semispan: 6.096
  chord: 1.8288
  elastic_axis: 0.33
  mass_axis: 0.43
  mass: 35.71
  pitch_inertia: 8.64
  bending_stiffness: 9.77e6
  torsion_stiffness: 0.987e6
stores: [{mass_ratio: 0.5, position: 0.5}
