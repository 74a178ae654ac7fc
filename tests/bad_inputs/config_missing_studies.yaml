# kind: config
# about: no studies at all
# base: ci
# expect: studies: required key is missing
studies: <delete>
