tasks:
  - task: task.yaml
    set: [1, 2]
