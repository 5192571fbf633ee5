seeds: 2
taks:
  - task: task.yaml
