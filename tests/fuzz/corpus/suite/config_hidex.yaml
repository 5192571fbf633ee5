# The original planner's own task folders that use free-sphere robots, read directly (they need ../shared beside
# the repository, as in the development setup), 20 seeds each with their own budgets: the benchmark of issue 4,
# comparable with ../shared/reference/hidex-results.md.
seeds: 20
tasks:
  - name: t5
    task: task.yaml
  - name: t7
    task: task.yaml
  - name: t9
    task: task.yaml
  - name: t11
    task: task.yaml
  - name: t13
    task: task.yaml
  - name: t15
    task: task.yaml
  - name: t17
    task: task.yaml
  - name: t19
    task: task.yaml
