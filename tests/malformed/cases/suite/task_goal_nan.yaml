tasks:
  - task: task.yaml
    goal: [.nan, 0, 1, 0, 0, 0, 1]
