tasks:
  - task: 5
