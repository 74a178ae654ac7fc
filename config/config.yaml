# wingstore pipeline: every study of the paper's figures (work in progress, issue 4).
# Studies are declarative: a base case (the case schema, docs/case.md), an analysis and
# sweep axes (any case key path).  Choices where the paper is silent are made here, once,
# and marked CHOICE; they go into the figures' captions and the data's attributes.
#
# YAML note: Snakemake reads this file as YAML 1.1, so write exponents with a sign
# (9.77e+6, not 9.77e6).

chunk_size: 20

# CHOICE: the paper's AR 6.16 tip-weight wing (Goland & Luke 1948) has no public data
# (benchmarks.md section 2).  Stand-in: the Goland wing with semispan 5.633 m
# (AR = 2 l / c = 6.16) and a tip store of 0.2 wing masses, K = 0.1 c.
# CHOICE: wing stores of Figs. 7-8 and 11-14: c.g. 0.3 c aft of the elastic axis,
# K = 0.1 c (a store behind the axis lowers the flutter speed: Runyan & Sewall).
# CHOICE: static figures: theta_0 = 1 deg, gravity 9.80665 m/s^2 (store weights on).
# CHOICE: equivalent plate t/c = 0.10, nu = 0.3 (docs/theory.md section 3).

studies:
  fig02_goland:
    analysis: divergence
    base: &goland
      wing: {semispan: 6.096, chord: 1.8288, elastic_axis: 0.33, mass_axis: 0.43,
             mass: 35.71, pitch_inertia: 8.64, bending_stiffness: 9.77e+6,
             torsion_stiffness: 0.987e+6}
    axes:
      wing.sweep: {start: -50, stop: 10, num: 25}
      wing.shear_ratio: [0, 100, 1000]
  fig02_tip_weight_stand_in:
    analysis: divergence
    base: &stand_in
      wing: {semispan: 5.633, chord: 1.8288, elastic_axis: 0.33, mass_axis: 0.43,
             mass: 35.71, pitch_inertia: 8.64, bending_stiffness: 9.77e+6,
             torsion_stiffness: 0.987e+6}
    axes:
      wing.sweep: {start: -50, stop: 10, num: 25}
      wing.shear_ratio: [0, 100, 1000]
  fig03_tip_store_mass:
    analysis: static
    base:
      wing: {semispan: 5.633, chord: 1.8288, elastic_axis: 0.33, mass_axis: 0.43,
             mass: 35.71, pitch_inertia: 8.64, bending_stiffness: 9.77e+6,
             torsion_stiffness: 0.987e+6, shear_ratio: 100}
      tip_store: {mass_ratio: 0.0, offset: 0.0, gyration: 0.1}
    axes:
      wing.sweep: [-30, 0, 15]
      tip_store.mass_ratio: [0.0, 0.5, 1.0]
    options: {pressure_ratio: 0.7}
  fig04_tip_store_offset:
    analysis: static
    base:
      wing: {semispan: 5.633, chord: 1.8288, elastic_axis: 0.33, mass_axis: 0.43,
             mass: 35.71, pitch_inertia: 8.64, bending_stiffness: 9.77e+6,
             torsion_stiffness: 0.987e+6, shear_ratio: 100}
      tip_store: {mass_ratio: 0.5, offset: 0.0, gyration: 0.1}
    axes:
      wing.sweep: [-30, 0, 15]
      tip_store.offset: [-0.2, 0.0, 0.2]
    options: {pressure_ratio: 0.7}
  fig05_wing_store_position:
    analysis: static
    base:
      wing: {semispan: 5.633, chord: 1.8288, elastic_axis: 0.33, mass_axis: 0.43,
             mass: 35.71, pitch_inertia: 8.64, bending_stiffness: 9.77e+6,
             torsion_stiffness: 0.987e+6, shear_ratio: 100}
      stores: [{mass_ratio: 0.5, position: 0.5, offset: 0.0, gyration: 0.1}]
    axes:
      wing.sweep: [-30, 0, 15]
      stores[0].position: [0.25, 0.5, 0.75]
    options: {pressure_ratio: 0.7}
  fig06_shear_flexibility:
    analysis: modes
    base:
      <<: *goland
      stores: [{mass_ratio: 0.0, position: 0.5, offset: 0.3, gyration: 0.1}]
    axes:
      wing.shear_ratio: [0, 10, 30, 100, 300, 1000]
      stores[0].mass_ratio: [0.0, 0.5]
  fig07_store_mass:
    analysis: modes
    base:
      wing: {semispan: 6.096, chord: 1.8288, elastic_axis: 0.33, mass_axis: 0.43,
             mass: 35.71, pitch_inertia: 8.64, bending_stiffness: 9.77e+6,
             torsion_stiffness: 0.987e+6, shear_ratio: 100}
      stores: [{mass_ratio: 0.0, position: 0.5, offset: 0.3, gyration: 0.1}]
    axes:
      stores[0].mass_ratio: {start: 0.0, stop: 1.0, num: 11}
      stores[0].position: [0.25, 0.5, 0.75]
  fig08_tip_mass_and_store_position:
    analysis: modes
    base:
      wing: {semispan: 6.096, chord: 1.8288, elastic_axis: 0.33, mass_axis: 0.43,
             mass: 35.71, pitch_inertia: 8.64, bending_stiffness: 9.77e+6,
             torsion_stiffness: 0.987e+6, shear_ratio: 100}
      stores: [{mass_ratio: 0.5, position: 0.5, offset: 0.3, gyration: 0.1}]
      tip_store: {mass_ratio: 0.0, offset: 0.0, gyration: 0.1}
    axes:
      stores[0].position: {start: 0.0, stop: 1.0, num: 21}
      tip_store.mass_ratio: [0.0, 0.1, 0.3, 1.0]
  fig10_tip_weight_offset:
    analysis: flutter
    base:
      wing: {semispan: 5.633, chord: 1.8288, elastic_axis: 0.33, mass_axis: 0.43,
             mass: 35.71, pitch_inertia: 8.64, bending_stiffness: 9.77e+6,
             torsion_stiffness: 0.987e+6, warping: true}
      tip_store: {mass_ratio: 0.2, offset: 0.0, gyration: 0.1}
    axes:
      tip_store.offset: {start: -0.1, stop: 0.5, num: 13}
      wing.shear_ratio: [0, 100]
  fig11_12_sweep:
    analysis: flutter
    base:
      <<: *goland
      stores: [{mass_ratio: 0.0, position: 0.5, offset: 0.3, gyration: 0.1}]
    axes:
      wing.sweep: {start: -60, stop: 60, num: 25}
      stores[0].mass_ratio: [0.0, 0.7]
      wing.shear_ratio: [0, 100]
  fig13_14_store_position:
    analysis: flutter
    base:
      <<: *goland
      stores: [{mass_ratio: 0.1, position: 0.5, offset: 0.3, gyration: 0.1}]
    axes:
      stores[0].position: {start: 0.0, stop: 1.0, num: 21}
      stores[0].mass_ratio: [0.1, 0.3, 0.7]
      wing.shear_ratio: [0, 100]
