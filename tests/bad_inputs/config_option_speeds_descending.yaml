# kind: config
# about: V-g speeds that run backwards
# base: ci
# expect: studies.fig09_vg_tip_weight.options.speeds
# expect: must be ascending speeds in (0, 10000]
studies:
  fig09_vg_tip_weight:
    options: {speeds: [300, 200, 100]}
