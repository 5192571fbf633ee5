tasks:
  - task: [task.yaml
