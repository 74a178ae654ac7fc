# kind: config
# about: a negative chunk size
# base: ci
# expect: chunk_size = -3: must be an integer >= 1
chunk_size: -3
