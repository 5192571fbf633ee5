# The three-fingertip hand of the original planner's in-hand benchmark (the workspace boxes in the comments of its
# inhand task: fingers about 120 degrees apart around z), no palm, holding a cylinder of radius 0.9 and height 2
# at z = 1, turned 180 degrees about y. configs/suites/inhand.yaml runs it with random start and goal orientations;
# configs/suites/inhand-protocol.yaml with the original's objects.
object:
  cylinder: {radius: 0.9, height: 2}
  surface_points: 100
physics:
  friction: {robot: 0.8, environment: 0.3}
  weight: [0, 0, -0.1, 0, 0, 0]
robot:
  plugin: free_spheres
  config:
    fingers: 3
    radius: 0.1
    contact: patch
    workspaces:
      - [-0.8, 0.8, 0.2, 1.8, 0, 2]
      - [0.065, 1.665, -1.3, 0.3, 0, 2]
      - [-1.665, -0.065, -1.3, 0.3, 0, 2]
mechanics: {plugin: quasistatic}
task: {plugin: inhand}
start: [0, 0, 1, 0, 0, 0, 1]
goal: [0, 0, 1, 0, 1, 0, 0]
search:
  seed: 1
  time_budget_s: 5
  rrt:
    max_samples: 100
    goal_bias: 0.8
    goal_threshold: 0.08
    extend_translation: 0.2
    extend_rotation_deg: 20
    bounds: {lower: [-3, -1, 0], upper: [4, 1, 4]}
    feasibility: chain_contacts     # the contacts along a path chain into a Level-2 plan (docs/task-files.md)
  mcts: {level1_first_iterations: 10, level1_iterations: 1, level2_first_iterations: 10, level2_iterations: 1,
         final_level2_first_iterations: 20, final_level2_iterations: 5}
