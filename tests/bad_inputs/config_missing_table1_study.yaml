# kind: config
# about: Table 1 (reports/table1.md) needs both of its studies
# base: ci
# expect: studies.table1_goland: required key is missing
# expect: table1_goland, table1_stand_in
studies:
  table1_goland: <delete>
