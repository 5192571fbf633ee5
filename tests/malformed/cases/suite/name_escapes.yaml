tasks:
  - task: task.yaml
    name: ../../escape
