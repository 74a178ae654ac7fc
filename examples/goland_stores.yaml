# Goland wing, shear deformable (R = 100), swept forward, with a mid-span store and a tip store.
wing:
  semispan: 6.096
  chord: 1.8288
  elastic_axis: 0.33
  mass_axis: 0.43
  mass: 35.71
  pitch_inertia: 8.64
  bending_stiffness: 9.77e6
  torsion_stiffness: 0.987e6
  shear_ratio: 100
  sweep: -20
stores:
  - mass_ratio: 0.7          # mu_w = store mass / (mass * semispan)
    position: 0.5            # eta_w = x2/l
    offset: -0.1             # xi = E/c, c.g. aft of the elastic axis (here: ahead)
    gyration: 0.1            # K/c about the store's own c.g.
tip_store:
  mass_ratio: 0.2
  offset: 0.0
  gyration: 0.1
