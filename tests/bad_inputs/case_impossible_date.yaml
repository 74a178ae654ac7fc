# kind: case
# about: a value YAML reads as a date, and an impossible one
# expect: case_impossible_date.yaml: not valid YAML (a value it cannot read: month must be in 1..12)
wing:
  semispan: 6.096
  chord: 1.8288
  elastic_axis: 0.33
  mass_axis: 0.43
  mass: 35.71
  pitch_inertia: 8.64
  bending_stiffness: 9.77e6
  torsion_stiffness: 0.987e6
  sweep: 2024-13-01
