# The project's own task files for the seed's real robots: the DDHand (two planar two-link fingers) and arrays of
# delta robots, 20 seeds each (seeds 1 to 20) with their own budgets. Run with: dexplan bench configs/suites/robots.yaml
seeds: 20
tasks:
  - task: ../ddhand_flip_pinch.yaml
  - task: ../ddhand_occluded_grasp.yaml
  - task: ../ddhand_peg_in_hole_upward.yaml
  - task: ../ddhand_push_reorient.yaml
  - task: ../delta_planar_reorient.yaml
  - task: ../delta_pass_block.yaml
