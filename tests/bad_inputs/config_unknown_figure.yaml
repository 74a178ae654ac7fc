# kind: config
# about: a figure that does not exist
# base: ci
# expect: figures.fig99: unknown figure; allowed: fig02, fig03
figures:
  fig99: {caption: A figure the paper does not have.}
