time_budget_s: 0
tasks:
  - task: task.yaml
