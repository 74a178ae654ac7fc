# kind: case
# about: no wing section at all
# expect: wing: required section is missing
stores:
  - {mass_ratio: 0.5, position: 0.5}
