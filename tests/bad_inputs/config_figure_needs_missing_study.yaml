# kind: config
# about: a figure whose study is gone
# base: ci
# expect: figures.fig03: needs the study fig03_tip_store_mass
studies:
  fig03_tip_store_mass: <delete>
