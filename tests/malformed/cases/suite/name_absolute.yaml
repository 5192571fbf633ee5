tasks:
  - task: task.yaml
    name: /tmp/x
