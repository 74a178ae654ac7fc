# kind: config
# about: asking for no modes at all
# base: ci
# expect: studies.fig07_store_mass.options.count = 0
# expect: [1, 100]
studies:
  fig07_store_mass:
    options: {count: 0}
