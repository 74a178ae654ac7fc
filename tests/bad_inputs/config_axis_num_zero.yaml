# kind: config
# about: a range of zero points
# base: ci
# expect: studies.fig02_goland.axes.wing.sweep.num = 0: must be an integer in [1, 100000]
studies:
  fig02_goland:
    axes:
      wing.sweep: {start: -50, stop: 10, num: 0}
