# kind: config
# about: a misspelt analysis (config/schema.yaml)
# base: ci
# expect: studies.fig02_goland.analysis = 'flutterr': must be one of modes, static, divergence, flutter, vg
studies:
  fig02_goland:
    analysis: flutterr
