# kind: case
# about: the tip store sits at eta = 1 by definition
# expect: tip_store.position: unknown key
# expect: allowed: mass_ratio, offset, gyration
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
  position: 0.9
