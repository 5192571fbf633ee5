first_seed: -1
tasks:
  - task: task.yaml
