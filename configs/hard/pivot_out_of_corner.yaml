# Lay a standing block down out of a corner with one fingertip, quasi-statically: the block stands on end in the
# corner of two walls, against both; the finger presses on its top and pulls it away from the wall by friction, so
# the block tips over its bottom edge and its top comes down away from the wall until it lies flat. The reverse of
# pivot_into_corner, with a heavier, thicker block.
object:
  box: {size: [1.4, 1.0, 0.6]}
  surface_points: 100
  disabled_normal_directions: [[0, -1, 0]]   # the side on the side wall (inward normal -y)
environment:
  - box: {size: [8, 8, 1], at: [0, 0, -0.5]}       # table, top at z = 0
  - box: {size: [1, 8, 3], at: [0.5, 0, 1.5]}      # wall, its face at x = 0
  - box: {size: [8, 1, 3], at: [-3, 1.0, 1.5]}     # side wall, its face at y = 0.5
physics:
  friction: {robot: 0.45, environment: 0.3}
  weight: [0, 0, -0.5, 0, 0, 0]
robot: {plugin: free_spheres, config: {fingers: 1, radius: 0.2, contact: patch}}
mechanics: {plugin: quasistatic}
task: {plugin: extrinsic_dexterity}
start: [-0.3, 0, 0.7, 0, -0.7071068, 0, 0.7071068]    # standing on end in the corner, its old top on the wall
goal: [-1.2, 0, 0.3, 0, 0, 0, 1]                      # lying flat away from the wall
search:
  seed: 1
  time_budget_s: 5
  rrt:
    goal_bias: 0.9
    goal_threshold: 0.15
    extend_translation: 0.5
    extend_rotation_deg: 90
    bounds: {lower: [-2.5, 0, 0], upper: [0, 0, 2]}    # y stays 0: the motion is planar
    refine_distance: 1.0
  mcts: {level1_first_iterations: 10, level1_iterations: 2, final_level2_first_iterations: 20}
