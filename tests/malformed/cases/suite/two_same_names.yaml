tasks:
  - task: task.yaml
  - task: task.yaml
