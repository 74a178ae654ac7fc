# kind: case
# about: a YAML list, not a mapping
# expect: case = list
# expect: must be a mapping with sections wing, stores, tip_store
- wing
- stores
