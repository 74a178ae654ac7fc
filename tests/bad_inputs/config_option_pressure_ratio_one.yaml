# kind: config
# about: a static response at the divergence pressure itself
# base: ci
# expect: studies.fig03_tip_store_mass.options.pressure_ratio = 1.0
# expect: [0, 1)
studies:
  fig03_tip_store_mass:
    options: {pressure_ratio: 1.0}
