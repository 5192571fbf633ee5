tasks:
  - task: task.yaml
    goal: [0, 0, 1, 0, 0, 0, 5]
