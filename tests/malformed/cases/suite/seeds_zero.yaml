seeds: 0
tasks:
  - task: task.yaml
