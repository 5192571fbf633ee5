object:
  box: {size: [1, 1, 1]}
  surface_points: 40
  surface_points_file: assets/outward_normals.csv
environment:
  - box: {size: [8, 8, 1], at: [0, 0, -0.5]}
physics:
  friction: {robot: 0.8, environment: 0.8}
  weight: [0, 0, -1, 0, 0, 0]
robot:
  plugin: free_spheres
  config: {fingers: 1, radius: 0.1, contact: patch}
mechanics:
  plugin: quasidynamic
task:
  plugin: extrinsic_dexterity
start: [0, 0, 0.5, 0, 0, 0, 1]
goal: [1, 0, 0.5, 0, 0, 0, 1]
search:
  seed: 1
  time_budget_s: 2
  rrt:
    goal_threshold: 0.1
    rotation_axis: [0, 0, 1]
    max_samples: 50
    goal_bias: 0.7
    extend_translation: 0.7
    extend_rotation_deg: 120
    translation_weight: 1
    rotation_weight: 1
    feasibility: any_contacts
    refine_distance: 0
  mcts:
    eta1: 0.1
    eta2: 0.1
    level1_first_iterations: 10
    level1_iterations: 3
    level2_first_iterations: 20
    level2_iterations: 5
    final_level2_first_iterations: 50
    final_level2_iterations: 5
