tasks:
  - task: task.yaml
    seeds: 0
