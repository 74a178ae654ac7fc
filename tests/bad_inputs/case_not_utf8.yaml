# kind: case
# about: a latin-1 file
# expect: case_not_utf8.yaml: case file is not UTF-8 text

# étude (latin-1)
wing:
  semispan: 6.096
  chord: 1.8288
  elastic_axis: 0.33
  mass_axis: 0.43
  mass: 35.71
  pitch_inertia: 8.64
  bending_stiffness: 9.77e6
  torsion_stiffness: 0.987e6
