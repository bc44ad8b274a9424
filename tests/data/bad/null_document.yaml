# expect: the YAML document is empty (null)
# line: 3
--- ~
