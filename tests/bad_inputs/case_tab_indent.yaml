# kind: case
# about: a tab used for indentation
# expect: not valid YAML at line 6
# expect: found character '\t' that cannot start any token
wing:
	semispan: 6.096
