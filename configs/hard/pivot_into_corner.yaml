# Stand a block up in a corner with one fingertip, quasi-statically: the block lies with its +x end against a wall
# and its +y side against a second wall at right angles; the finger pushes the far end towards the corner, the end
# rides up the wall and the block turns 90 degrees about y, sliding along the side wall, until it stands in the
# corner. Slipperier walls and a longer, narrower block than flip_against_wall.
object:
  box: {size: [1.6, 1.2, 0.5]}
  surface_points: 100
  disabled_normal_directions: [[-1, 0, 0], [0, -1, 0]]   # the faces on the two walls (inward normals)
environment:
  - box: {size: [8, 8, 1], at: [0, 0, -0.5]}       # table, top at z = 0
  - box: {size: [1, 8, 3], at: [0.5, 0, 1.5]}      # wall, its face at x = 0
  - box: {size: [8, 1, 3], at: [-3, 1.1, 1.5]}     # side wall, its face at y = 0.6
physics:
  friction: {robot: 0.3, environment: 0.1}
  weight: [0, 0, -0.6, 0, 0, 0]
robot: {plugin: free_spheres, config: {fingers: 1, radius: 0.2, contact: patch}}
mechanics: {plugin: quasistatic}
task: {plugin: extrinsic_dexterity}
start: [-0.8, 0, 0.25, 0, 0, 0, 1]                   # lying flat in the corner
goal: [-0.25, 0, 0.8, 0, 0.7071068, 0, 0.7071068]     # standing on its +x end, +90 degrees about y
search:
  seed: 1
  time_budget_s: 5
  rrt:
    goal_bias: 0.95
    goal_threshold: 0.15
    extend_translation: 0.5
    extend_rotation_deg: 120
    bounds: {lower: [-2, 0, 0], upper: [0, 0, 2]}    # y stays 0: the motion is planar
    refine_distance: 1.0
  mcts: {level1_first_iterations: 10, level1_iterations: 2, final_level2_first_iterations: 20}
