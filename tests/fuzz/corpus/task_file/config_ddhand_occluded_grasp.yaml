# DDHand: grasp a flat block whose far end is against a wall (appendix II-C). The block lies flat against a
# cube-shaped obstacle, so the hand cannot pinch it as it lies: it pivots the block up against the obstacle with
# one finger, then grasps and lifts it, the fingers moving only where they can reach (horizontal rod fingertips,
# quasi-static). The RRT keeps the robot contacts along its tree. Lengths in cm (scale 100).
object:
  box: {size: [3.4, 3.4, 1]}
  surface_points: 40
  surface_points_plane: [0, 1, 0]
  disabled_normal_directions: [[-1, 0, 0]]        # the end face at the obstacle cannot be touched
environment:
  - box: {size: [20, 20, 1], at: [0, 0, -0.5]}          # table, top at z = 0
  - box: {size: [1.5, 1.5, 1.5], at: [0.75, 0, 0.75]}   # the obstacle, its face at x = 0
physics:
  friction: {robot: 0.8, environment: 0.4}
  weight: [0, 0, -0.1, 0, 0, 0]
robot:
  plugin: ddhand
  config: {hand_pose: [-1, 0, 8.3, 0, 0, 0, 1], finger_type: horizontal, scale: 100, relocation_distance: 0.8}
mechanics: {plugin: quasistatic}
task: {plugin: extrinsic_dexterity}
start: [-1.6999, 0, 0.4999, 0, 0, 0, 1]
goal: [-0.5, 0, 1.7, 0, 0.7071068, 0, 0.7071068]        # standing on end against the obstacle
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
