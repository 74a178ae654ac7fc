# kind: case
# about: a file with only comments
# expect: case = nothing (empty file)
# expect: must be a mapping with sections wing, stores, tip_store
