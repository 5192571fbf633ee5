# DDHand: stand a flat block up against a wall (ddhand_occluded_grasp, harder): the block, shorter and thicker,
# lies with its far end against a wall taller than the block is thick and more slippery than the table; the hand
# pivots it up the wall with one rod fingertip, the other catching it, until it stands on end against the wall,
# then slides it up the wall, pinched, until it is 0.3 clear of the table.
# Horizontal rod fingertips, quasi-static. The RRT keeps the robot contacts along its tree. Lengths in cm (scale
# 100).
object:
  box: {size: [3, 3.4, 1.2]}
  surface_points: 40
  surface_points_plane: [0, 1, 0]
  disabled_normal_directions: [[-1, 0, 0]]        # the end face at the obstacle cannot be touched
environment:
  - box: {size: [20, 20, 1], at: [0, 0, -0.5]}          # table, top at z = 0
  - box: {size: [1.5, 20, 2.5], at: [0.75, 0, 1.25]}    # the wall, its face at x = 0, 2.5 high
physics:
  friction: {robot: 0.6, environment: 0.2}
  weight: [0, 0, -0.1, 0, 0, 0]
robot:
  plugin: ddhand
  config: {hand_pose: [-1, 0, 8.3, 0, 0, 0, 1], finger_type: horizontal, scale: 100, relocation_distance: 0.8}
mechanics: {plugin: quasistatic}
task: {plugin: extrinsic_dexterity}
start: [-1.4999, 0, 0.5999, 0, 0, 0, 1]
goal: [-0.6, 0, 1.8, 0, 0.7071068, 0, 0.7071068]        # on end against the wall, lifted 0.3 off the table
search:
  seed: 1
  time_budget_s: 5
  rrt:
    max_samples: 50
    goal_bias: 0.8
    goal_threshold: 0.5
    extend_translation: 0.5
    extend_rotation_deg: 120
    bounds: {lower: [-1.7, 0, 0], upper: [1, 0, 3.5]}
    feasibility: keep_contacts
    refine_distance: 0.1
  mcts: {level1_first_iterations: 10, level1_iterations: 2, level2_first_iterations: 20, level2_iterations: 5,
         final_level2_first_iterations: 20, final_level2_iterations: 5}
