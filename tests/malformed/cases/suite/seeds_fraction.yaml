seeds: 1.5
tasks:
  - task: task.yaml
