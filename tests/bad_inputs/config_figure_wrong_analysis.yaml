# kind: config
# about: a figure's study with another analysis than the figure draws
# base: ci
# expect: figures.fig03
# expect: fig03_tip_store_mass
# expect: static
studies:
  fig03_tip_store_mass:
    analysis: divergence
    options: <delete>
