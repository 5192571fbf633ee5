include: [nowhere.yaml]
tasks:
  - task: task.yaml
