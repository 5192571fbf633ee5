tasks:
  - task: task.yaml
    name: a/b
