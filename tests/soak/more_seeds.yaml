# The soak's second round of the robot and in-hand tasks: seeds 101 to 200 of configs/suites/robots.yaml and
# configs/suites/inhand.yaml (which run_soak.sh runs with seeds 1 to 100), so that the soak has 10,450 runs in all.
first_seed: 101
seeds: 100
tasks:
  - task: ../../configs/ddhand_flip_pinch.yaml
  - task: ../../configs/ddhand_occluded_grasp.yaml
  - task: ../../configs/ddhand_peg_in_hole_upward.yaml
  - task: ../../configs/ddhand_push_reorient.yaml
  - task: ../../configs/delta_planar_reorient.yaml
  - task: ../../configs/delta_pass_block.yaml
  - {task: ../../configs/inhand_protocol_3_fingers.yaml, random: {orientations: so3}, goal_threshold_deg: 5}
  - {task: ../../configs/inhand_protocol_4_fingers.yaml, random: {orientations: so3}, goal_threshold_deg: 5}
  - {task: ../../configs/inhand_protocol_5_fingers.yaml, random: {orientations: so3}, goal_threshold_deg: 5}
  - {task: ../../configs/inhand_3_fingers.yaml, random: {orientations: so3}, goal_threshold_deg: 5}
  - {task: ../../configs/inhand_4_fingers.yaml, random: {orientations: so3}, goal_threshold_deg: 5}
  - {task: ../../configs/inhand_5_fingers.yaml, random: {orientations: so3}, goal_threshold_deg: 5}
