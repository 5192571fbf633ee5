# The original planner's own task folders for its real robots (fixed_ddhand and delta_array), read directly (they
# need ../shared beside the repository, as in the development setup), 20 seeds each with their own budgets: the
# benchmark of issue 7, comparable with ../shared/reference/hidex-results.md.
seeds: 20
tasks:
  - task: ../../../shared/hidex-tasks/ddhand_tasks/ddhand_flip_pinch
  - task: ../../../shared/hidex-tasks/ddhand_tasks/ddhand_occluded_grasp
  - task: ../../../shared/hidex-tasks/ddhand_tasks/ddhand_peg_in_hole_upward
  - task: ../../../shared/hidex-tasks/ddhand_tasks/ddhand_push_reorient
  - task: ../../../shared/hidex-tasks/delta_array_tasks/planar_reorient
