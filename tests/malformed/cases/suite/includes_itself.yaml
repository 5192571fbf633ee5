include: [includes_itself.yaml]
tasks:
  - task: task.yaml
