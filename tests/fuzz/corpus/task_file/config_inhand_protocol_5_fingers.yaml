# The five-fingertip hand of the original planner's in-hand benchmark (the workspace boxes in the comments of its
# inhand task: four fingers side by side along x on the +y side and a thumb opposite), no palm, holding a long
# ellipsoid (semi-axes 1.5, 0.6, 0.5), turned 180 degrees about y. configs/suites/inhand.yaml runs it with random
# start and goal orientations; configs/suites/inhand-protocol.yaml with the original's objects.
object:
  ellipsoid: {semi_axes: [1.5, 0.6, 0.5]}
  surface_points: 100
physics:
  friction: {robot: 0.8, environment: 0.3}
  weight: [0, 0, -0.1, 0, 0, 0]
robot:
  plugin: free_spheres
  config:
    fingers: 5
    radius: 0.1
    contact: patch
    workspaces:
      - [-3, 0, 0, 1.5, -1, 1]
      - [-2, 1, 0, 1.5, -1, 1]
      - [-1, 2, 0, 1.5, -1, 1]
      - [0, 3, 0, 1.5, -1, 1]
      - [0, 3.5, -1.5, 1, -1, 1]
mechanics: {plugin: quasistatic}
task: {plugin: inhand}
start: [0, 0, 0, 0, 0, 0, 1]
goal: [0, 0, 0, 0, 1, 0, 0]
search:
  seed: 1
  time_budget_s: 5
  rrt:
    max_samples: 100
    goal_bias: 0.8
    goal_threshold: 0.08
    extend_translation: 0.2
    extend_rotation_deg: 20
    bounds: {lower: [-3, -1, -1], upper: [4, 1, 4]}
    feasibility: chain_contacts     # the contacts along a path chain into a Level-2 plan (docs/task-files.md)
  mcts: {level1_first_iterations: 10, level1_iterations: 1, level2_first_iterations: 10, level2_iterations: 1,
         final_level2_first_iterations: 20, final_level2_iterations: 5}
