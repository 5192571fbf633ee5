tasks:
  - task: task.yaml
    goal_threshold_deg: 200
