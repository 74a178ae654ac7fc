# kind: config
# about: YAML 1.1 (snakemake) reads 9.77e6 as a string; write 9.77e+6
# base: ci
# expect: studies.fig02_goland.base.wing.bending_stiffness = '9.77e6': must be a number in (0, 1e+13]
studies:
  fig02_goland:
    base:
      wing: {bending_stiffness: 9.77e6}
