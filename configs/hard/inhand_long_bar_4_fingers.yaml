# In-hand rotation of a long bar with four fingertips and no environment: a bar 1.2 long and 0.25 thick, held
# between fingers on its four sides, is turned 120 degrees about y as written (in the hard suite: between
# orientations drawn on SO(3), within 5 degrees); each finger keeps to its own side, so the fingers at the bar's
# ends must regrasp as it swings (quasi-static balance).
object:
  box: {size: [1.2, 0.25, 0.25]}
  surface_points: 120
physics:
  friction: {robot: 0.4}
  weight: [0, 0, -0.1, 0, 0, 0]
robot:
  plugin: free_spheres
  config:
    fingers: 4
    radius: 0.06
    contact: patch
    # one box per finger, [xmin, xmax, ymin, ymax, zmin, zmax]
    workspaces:
      - [-0.8, -0.05, -0.4, 0.4, -0.8, 0.8]    # -x side
      - [0.05, 0.8, -0.4, 0.4, -0.8, 0.8]      # +x side
      - [-0.7, 0.7, -0.5, -0.08, -0.8, 0.8]    # -y side
      - [-0.7, 0.7, 0.08, 0.5, -0.8, 0.8]      # +y side
mechanics: {plugin: quasistatic}
task: {plugin: inhand}
start: [0, 0, 0, 0, 0, 0, 1]
goal: [0, 0, 0, 0, 0.8660254, 0, 0.5]    # +120 degrees about y, same place
search:
  seed: 1
  time_budget_s: 5
  rrt:
    max_samples: 100
    goal_bias: 0.8
    goal_threshold: 0.08
    extend_translation: 0.2
    extend_rotation_deg: 20
    bounds: {lower: [-0.2, -0.2, -0.2], upper: [0.2, 0.2, 0.2]}
  mcts: {level1_iterations: 1, level2_first_iterations: 10, level2_iterations: 1, final_level2_first_iterations: 20}
