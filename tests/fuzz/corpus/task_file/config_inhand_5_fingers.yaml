# In-hand reorientation with a five-fingered hand and no environment: a rod-like cylinder lying along x, pinched
# between four fingertips in a row on its +y side and a thumb on its -y side, is turned 90 degrees about y until
# it stands upright (task inhand, quasi-static).
object:
  cylinder: {radius: 0.3, height: 1.4}
  surface_points: 120
physics:
  friction: {robot: 0.8}
  weight: [0, 0, -0.1, 0, 0, 0]
robot:
  plugin: free_spheres
  config:
    fingers: 5
    radius: 0.1
    contact: patch
    # one box per finger, [xmin, xmax, ymin, ymax, zmin, zmax]
    workspaces:
      - [-1.0, -0.2, 0.2, 0.8, -0.9, 0.9]    # four fingers side by side on the +y side
      - [-0.6, 0.2, 0.2, 0.8, -0.9, 0.9]
      - [-0.2, 0.6, 0.2, 0.8, -0.9, 0.9]
      - [0.2, 1.0, 0.2, 0.8, -0.9, 0.9]
      - [-1.0, 1.0, -0.8, -0.2, -0.9, 0.9]   # thumb, opposite
mechanics: {plugin: quasistatic}
task: {plugin: inhand}
start: [0, 0, 0, 0, 0.7071068, 0, 0.7071068]   # axis along x
goal: [0, 0, 0, 0, 0, 0, 1]                    # axis along z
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
