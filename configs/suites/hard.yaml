# Harder tasks of the project's families (configs/hard/): one fingertip pushing over a step and into a pocket,
# pivoting into and out of corners, a tall box tipped over a table's edge and caught, in-hand rotations of a thin
# plate and a long bar (start and goal drawn on SO(3), 5 degrees), the DDHand against a wall and in a tight slot,
# and the 64-robot (8 x 8) delta array through a gap, around an obstacle and on a long carry. 20 seeds each, each
# task's own budget (5 s; 10 s for the array).
# Run with: dexplan bench configs/suites/hard.yaml
seeds: 20
tasks:
  - task: ../hard/push_over_step.yaml
  - task: ../hard/push_into_pocket.yaml
  - task: ../hard/pivot_into_corner.yaml
  - task: ../hard/pivot_out_of_corner.yaml
  - task: ../hard/tip_over_edge_catch.yaml
  - {task: ../hard/inhand_thin_plate_3_fingers.yaml, random: {orientations: so3}, goal_threshold_deg: 5}
  - {task: ../hard/inhand_long_bar_4_fingers.yaml, random: {orientations: so3}, goal_threshold_deg: 5}
  - task: ../hard/ddhand_wall_stand_up.yaml
  - task: ../hard/ddhand_tight_slot_upward.yaml
  - task: ../hard/delta_8x8_gap.yaml
  - task: ../hard/delta_8x8_around_obstacle.yaml
  - task: ../hard/delta_8x8_long_carry.yaml
