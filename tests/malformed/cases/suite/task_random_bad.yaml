tasks:
  - task: task.yaml
    random: {orientations: s2}
