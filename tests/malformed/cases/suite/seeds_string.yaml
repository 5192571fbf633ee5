seeds: many
tasks:
  - task: task.yaml
