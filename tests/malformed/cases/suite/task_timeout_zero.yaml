tasks:
  - task: task.yaml
    timeout_s: 0
