# kind: case
# about: a python tag: refused by the safe loader, never run (it would create a file)
# expect: not valid YAML at line 5
# expect: could not determine a constructor for the tag
!!python/object/apply:os.system ["touch pwned"]
