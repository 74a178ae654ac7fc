# kind: config
# about: a list mixing a number and a string
# base: ci
# expect: studies.fig02_goland at
# expect: wing.sweep = 'ten'
# expect: must be a number in (-90, 90)
studies:
  fig02_goland:
    axes:
      wing.sweep: [0, "ten"]
