object: |
  x
 bad
