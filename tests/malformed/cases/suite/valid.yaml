seeds: 2
tasks:
  - task: task.yaml
