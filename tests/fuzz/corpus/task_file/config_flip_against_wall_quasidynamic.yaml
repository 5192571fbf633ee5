# Stand a flat block up by pivoting it against a wall, as flip_against_wall_quasistatic.yaml but checked with
# quasi-dynamic steps (discrete dynamics) instead of force balance: a single fingertip pushes the far end towards
# the wall, the end at the wall rides up it and the block turns 90 degrees about y until it stands on that end.
object:
  box: {size: [2, 2, 0.6]}
  surface_points: 100
  disabled_normal_directions: [[-1, 0, 0]]   # the end face at the wall (inward normal -x) cannot be touched
environment:
  - box: {size: [8, 8, 1], at: [0, 0, -0.5]}     # table, top at z = 0
  - box: {size: [1, 8, 3], at: [0.5, 0, 1.5]}    # wall, its face at x = 0
physics:
  friction: {robot: 0.5, environment: 0.2}
  weight: [0, 0, -0.1, 0, 0, 0]
robot: {plugin: free_spheres, config: {fingers: 1, radius: 0.3, contact: patch}}
mechanics: {plugin: quasidynamic}
task: {plugin: extrinsic_dexterity}
start: [-1, 0, 0.3, 0, 0, 0, 1]                        # lying flat, +x end face on the wall
goal: [-0.3, 0, 1, 0, 0.7071068, 0, 0.7071068]         # standing on that end, +90 degrees about y
search:
  seed: 1
  time_budget_s: 5
  rrt:
    goal_bias: 0.95
    goal_threshold: 0.3
    extend_translation: 0.5
    extend_rotation_deg: 120
    bounds: {lower: [-2, 0, 0], upper: [0, 0, 2]}    # y stays 0: the motion is planar
    refine_distance: 1.0
  mcts: {level1_first_iterations: 10, level1_iterations: 2, final_level2_first_iterations: 20}
