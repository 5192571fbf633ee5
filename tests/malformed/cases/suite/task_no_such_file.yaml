tasks:
  - task: nowhere.yaml
