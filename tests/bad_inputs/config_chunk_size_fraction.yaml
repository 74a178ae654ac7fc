# kind: config
# about: a fractional chunk size
# base: ci
# expect: chunk_size = 2.5: must be an integer >= 1
chunk_size: 2.5
