# kind: config
# about: studies as a list
# base: ci
# expect: studies = []: must be a mapping
studies: []
