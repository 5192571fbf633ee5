# The project's own task files for the seed's real robots: the DDHand (two planar two-link fingers) and arrays of
# delta robots, 20 seeds each (seeds 1 to 20) with their own budgets. Run with: dexplan bench configs/suites/robots.yaml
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
