seeds: .nan
tasks:
  - task: task.yaml
