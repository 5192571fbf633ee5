# DDHand: push a peg up into a tight slot in the ceiling (ddhand_peg_in_hole_upward, tighter): this task's gravity
# points up (+z), so the peg rests on the "floor" above it; the hand holds it a third of the way into a slot only
# 0.04 wider than it and pushes it all the way in, regrasping on the way, with less friction to hold it by.
# Horizontal rod fingertips, quasi-static. Lengths in cm (scale 100).
object:
  box: {size: [1, 3.4, 3.4]}
  surface_points: 40
  surface_points_plane: [0, 1, 0]
environment:
  - box: {size: [1, 5.4, 3.4], at: [-1.02, 0, 1.7]}     # the two sides of the slot, faces at x = -0.52 and 0.52
  - box: {size: [1, 5.4, 3.4], at: [1.02, 0, 1.7]}
  - box: {size: [3, 1, 3.4], at: [0, 2.25, 1.7]}        # its front and back
  - box: {size: [3, 1, 3.4], at: [0, -2.25, 1.7]}
  - box: {size: [20, 20, 3.4], at: [0, 0, -1.69999]}    # the surface the hole is cut into
physics:
  friction: {robot: 0.7, environment: 0.5}
  weight: [0, 0, 0.1, 0, 0, 0]                          # upward
robot:
  plugin: ddhand
  config: {hand_pose: [0, 0, 11, 0, 0, 0, 1], finger_type: horizontal, scale: 100, relocation_distance: 0.8}
mechanics: {plugin: quasistatic}
task: {plugin: extrinsic_dexterity}
start: [0, 0, 3.9, 0, 0, 0, 1]                        # a third of it in the slot
goal: [0, 0, 1.7, 0, 0, 0, 1]
search:
  seed: 1
  time_budget_s: 5
  rrt:
    max_samples: 50
    goal_bias: 0.7
    goal_threshold: 0.174
    extend_translation: 0.5
    extend_rotation_deg: 30
    translation_weight: 1
    rotation_weight: 0.1
    bounds: {lower: [-1, 0, 1.7], upper: [1, 0, 5.2]}
    refine_distance: 0.1
  mcts: {level1_first_iterations: 10, level1_iterations: 1, level2_first_iterations: 20, level2_iterations: 5,
         final_level2_first_iterations: 20, final_level2_iterations: 5}
