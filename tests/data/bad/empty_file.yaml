# expect: the file is empty
# line: 0
