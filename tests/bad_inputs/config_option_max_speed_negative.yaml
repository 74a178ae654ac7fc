# kind: config
# about: a negative top speed for the flutter search
# base: ci
# expect: studies.fig10_tip_weight_offset.options.max_speed = -5
# expect: (0, 10000]
studies:
  fig10_tip_weight_offset:
    options: {max_speed: -5}
