tasks:
  - task: task.yaml
    sed: 3
