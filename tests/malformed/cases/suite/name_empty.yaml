tasks:
  - task: task.yaml
    name: ''
