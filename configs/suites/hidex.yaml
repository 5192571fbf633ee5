# The original planner's own task folders that use free-sphere robots, read directly (they need ../shared beside
# the repository, as in the development setup), 20 seeds each with their own budgets: the benchmark of issue 4,
# comparable with ../shared/reference/hidex-results.md.
seeds: 20
tasks:
  - task: ../../../shared/hidex-tasks/bookshelf
  - task: ../../../shared/hidex-tasks/pick_card
  - task: ../../../shared/hidex-tasks/peg_out_hole
  - task: ../../../shared/hidex-tasks/pushing
  - task: ../../../shared/hidex-tasks/reorient
  - task: ../../../shared/hidex-tasks/reorient_quasidynamic
  - task: ../../../shared/hidex-tasks/wall
  - task: ../../../shared/hidex-tasks/inhand
