# kind: case
# about: YAML 'yes' (a boolean) for a number
# expect: wing.chord = True
# expect: must be a number in (0, 100]
wing:
  semispan: 6.096
  chord: yes
  elastic_axis: 0.33
  mass_axis: 0.43
  mass: 35.71
  pitch_inertia: 8.64
  bending_stiffness: 9.77e6
  torsion_stiffness: 0.987e6
