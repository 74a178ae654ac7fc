# Coarse studies for CI: the same DAG as config/config.yaml, in seconds.
chunk_size: 2
studies:
  ci_flutter_store_map:
    analysis: flutter
    base:
      wing: {semispan: 6.096, chord: 1.8288, elastic_axis: 0.33, mass_axis: 0.43, mass: 35.71,
             pitch_inertia: 8.64, bending_stiffness: 9.77e+6, torsion_stiffness: 0.987e+6}
      stores: [{mass_ratio: 0.0, position: 0.5, offset: 0.3, gyration: 0.1}]
    axes:
      stores[0].position: {start: 0.2, stop: 1.0, num: 3}
      stores[0].mass_ratio: [0.1, 0.7]
  ci_divergence_sweep:
    analysis: divergence
    base:
      wing: {semispan: 6.096, chord: 1.8288, elastic_axis: 0.33, mass_axis: 0.43, mass: 35.71,
             pitch_inertia: 8.64, bending_stiffness: 9.77e+6, torsion_stiffness: 0.987e+6}
    axes:
      wing.sweep: {start: -50, stop: 10, num: 4}
      wing.shear_ratio: [0, 100]
