# In-hand reorientation with four fingertips and no environment: a cube held in the air between fingers on its
# four sides is turned 90 degrees about y by finger gaiting (task inhand, quasi-static force balance).
object:
  box: {size: [0.6, 0.6, 0.6]}
  surface_points: 100
physics:
  friction: {robot: 0.8}
  weight: [0, 0, -0.1, 0, 0, 0]
robot:
  plugin: free_spheres
  config:
    fingers: 4
    radius: 0.1
    contact: patch
    # one box per finger, [xmin, xmax, ymin, ymax, zmin, zmax]: each fingertip stays on its own side of the cube
    workspaces:
      - [-0.8, -0.2, -0.6, 0.6, -0.6, 0.6]    # -x side
      - [0.2, 0.8, -0.6, 0.6, -0.6, 0.6]      # +x side
      - [-0.6, 0.6, -0.8, -0.2, -0.6, 0.6]    # -y side
      - [-0.6, 0.6, 0.2, 0.8, -0.6, 0.6]      # +y side
mechanics: {plugin: quasistatic}
task: {plugin: inhand}
start: [0, 0, 0, 0, 0, 0, 1]
goal: [0, 0, 0, 0, 0.7071068, 0, 0.7071068]    # +90 degrees about y, same place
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
