# kind: config
# about: no points per job
# base: ci
# expect: chunk_size = 0: must be an integer >= 1
chunk_size: 0
