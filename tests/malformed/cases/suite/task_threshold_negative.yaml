tasks:
  - task: task.yaml
    goal_threshold: -1
