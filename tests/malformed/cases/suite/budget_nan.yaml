time_budget_s: .nan
tasks:
  - task: task.yaml
