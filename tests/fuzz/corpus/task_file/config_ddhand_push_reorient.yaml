# DDHand: turn a cube 90 degrees on the table by pushing and pivoting it (appendix II-C), the two rod fingertips
# taking turns and relocating over the cube's outline. Quasi-static. Lengths in cm (scale 100).
object:
  box: {size: [2, 2, 2]}
  surface_points: 40
  surface_points_plane: [0, 1, 0]
environment:
  - box: {size: [20, 20, 0.2], at: [0, 0, -0.1]}        # table, top at z = 0
physics:
  friction: {robot: 0.7, environment: 0.4}
  weight: [0, 0, -0.1, 0, 0, 0]
robot:
  plugin: ddhand
  config: {hand_pose: [0, 0, 8.6, 0, 0, 0, 1], finger_type: horizontal, scale: 100, relocation_distance: 0.8}
mechanics: {plugin: quasistatic}
task: {plugin: extrinsic_dexterity}
start: [0, 0, 0.99999, 0, 0, 0, 1]
goal: [0.1, 0, 0.99999, 0, 0.7071068, 0, 0.7071068]     # turned 90 degrees about y
search:
  seed: 1
  time_budget_s: 5
  rrt:
    max_samples: 50
    goal_bias: 0.8
    goal_threshold: 0.174
    extend_translation: 0.5
    extend_rotation_deg: 120
    bounds: {lower: [-1, 0, 0], upper: [1, 0, 1.5]}
    refine_distance: 0.05
  mcts: {level1_first_iterations: 10, level1_iterations: 1, level2_first_iterations: 10, level2_iterations: 1,
         final_level2_first_iterations: 20, final_level2_iterations: 5}
