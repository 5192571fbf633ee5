tasks:
  - task: task.yaml
    random: {positions: box}
