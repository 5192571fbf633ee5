tasks:
  - task: task.yaml
    set: {object: {kÿ: 1}}
