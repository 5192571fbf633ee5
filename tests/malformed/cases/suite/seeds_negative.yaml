seeds: -3
tasks:
  - task: task.yaml
