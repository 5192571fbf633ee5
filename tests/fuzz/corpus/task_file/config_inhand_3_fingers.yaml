# In-hand reorientation with three fingertips spaced around the object and no environment: an egg-shaped
# ellipsoid held in the air is twirled 90 degrees about the vertical axis by finger gaiting (task inhand,
# force-closure grasps).
object:
  ellipsoid: {semi_axes: [0.5, 0.35, 0.3]}
  surface_points: 100
physics:
  friction: {robot: 0.8}
  weight: [0, 0, -0.1, 0, 0, 0]
robot:
  plugin: free_spheres
  config:
    fingers: 3
    radius: 0.1
    contact: patch
    # one box per finger, [xmin, xmax, ymin, ymax, zmin, zmax], about 120 degrees apart around z
    workspaces:
      - [-0.6, 0.6, 0.1, 0.9, -0.5, 0.5]     # +y
      - [0.1, 0.9, -0.9, 0.2, -0.5, 0.5]     # +x, -y
      - [-0.9, -0.1, -0.9, 0.2, -0.5, 0.5]   # -x, -y
mechanics: {plugin: force_closure}
task: {plugin: inhand}
start: [0, 0, 0, 0, 0, 0, 1]
goal: [0, 0, 0, 0, 0, 0.7071068, 0.7071068]    # +90 degrees about z, same place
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
