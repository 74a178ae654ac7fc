# kind: config
# about: a misspelt study key (config/schema.yaml)
# base: ci
# expect: studies.fig02_goland.axis: unknown key (did you mean 'axes'?); allowed: analysis, base, axes, options
studies:
  fig02_goland:
    axis: {wing.sweep: [0]}
