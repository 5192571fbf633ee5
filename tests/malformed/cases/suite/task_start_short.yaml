tasks:
  - task: task.yaml
    start: [0, 0, 1]
