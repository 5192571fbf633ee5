# The environment-contact tasks: the project's own task files in configs/, 20 seeds each (seeds 1 to 20), each
# with its own time budget. Run with: dexplan bench configs/suites/env.yaml
seeds: 20
tasks:
  - name: t4
    task: task.yaml
  - name: t6
    task: task.yaml
  - name: t8
    task: task.yaml
  - name: t10
    task: task.yaml
  - name: t12
    task: task.yaml
  - name: t14
    task: task.yaml
  - name: t16
    task: task.yaml
