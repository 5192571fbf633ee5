# The original planner's own task folders for its real robots (fixed_ddhand and delta_array), read directly (they
# need ../shared beside the repository, as in the development setup), 20 seeds each with their own budgets: the
# benchmark of issue 7, comparable with ../shared/reference/hidex-results.md.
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
