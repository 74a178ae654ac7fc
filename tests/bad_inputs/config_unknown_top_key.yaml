# kind: config
# about: a misspelt top-level key
# base: ci
# expect: chunksize: unknown key (did you mean 'chunk_size'?); allowed: chunk_size, studies, figures
chunksize: 4
