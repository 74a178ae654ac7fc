# kind: config
# about: a misspelt option
# base: ci
# expect: studies.fig10_tip_weight_offset.options.max_sped: unknown option for flutter; allowed: max_speed
studies:
  fig10_tip_weight_offset:
    options: {max_sped: 300}
