tasks:
  - name: x
