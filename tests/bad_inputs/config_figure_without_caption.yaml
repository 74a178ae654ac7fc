# kind: config
# about: a figure without its caption
# base: ci
# expect: figures.fig02.caption: required key is missing
figures:
  fig02: {caption: <delete>}
