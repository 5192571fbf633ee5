# Extract a square peg from a close-fitting hole: the peg is flush with the rim and the gaps are narrower than a
# fingertip, so three fingertips start on its top face, tilt it against the hole walls, slide it upwards and
# re-grip until it is out and held above the hole (quasi-static).
object:
  box: {size: [2, 2, 4]}
  surface_points: 100
  disabled_normal_directions: [[0, 0, 1]]   # normals point inwards: no contacts on the bottom face
environment:
  # four walls leave a 2.6 x 2.6 hole around the 2 x 2 peg
  - box: {size: [1, 4, 4], at: [-1.8, 0, 2]}
  - box: {size: [1, 4, 4], at: [1.8, 0, 2]}
  - box: {size: [4, 1, 4], at: [0, 1.8, 2]}
  - box: {size: [4, 1, 4], at: [0, -1.8, 2]}
  - box: {size: [10, 10, 1], at: [0, 0, -0.5]}   # bottom of the hole, top at z = 0
physics:
  friction: {robot: 0.8, environment: 0.1}
  weight: [0, 0, -0.1, 0, 0, 0]
robot: {plugin: free_spheres, config: {fingers: 3, radius: 0.36, contact: patch}}
mechanics: {plugin: quasistatic}
task: {plugin: extrinsic_dexterity, config: {grasp_characteristic_length: 1.0}}
start: [0, 0, 2, 0, 0, 0, 1]
goal: [-0.45, -0.6, 8, 0, 0, 0, 1]          # bottom face 2 above the rim
search:
  seed: 1
  time_budget_s: 5
  rrt:
    max_samples: 100
    goal_threshold: 1.0
    extend_translation: 8
    extend_rotation_deg: 35
    bounds: {lower: [-2, -2, 0], upper: [2, 2, 8]}
    refine_distance: 1.0
  mcts: {level1_first_iterations: 5, level1_iterations: 3}
