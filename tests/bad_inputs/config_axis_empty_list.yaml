# kind: config
# about: an empty sweep
# base: ci
# expect: studies.fig02_goland.axes.wing.sweep = []: an axis needs at least one value
studies:
  fig02_goland:
    axes:
      wing.sweep: []
