# Take a book off a shelf: the book stands between two neighbours and in front of the back panel, so it cannot be
# grasped as it is. Three fingertips tilt/slide it out towards the reader (-y) and lift it clear (quasi-static).
object:
  box: {size: [1, 4, 4]}            # thickness x depth x height
  surface_points: 80
  # normals point into the object: no finger contacts on the bottom face (on the board) or the back face (on the
  # back panel), which the fingers cannot reach
  disabled_normal_directions: [[0, 0, 1], [0, -1, 0]]
environment:
  - box: {size: [1, 4, 4], at: [-1.1, 0, 2]}     # left neighbour
  - box: {size: [1, 4, 4], at: [1.1, 0, 2]}      # right neighbour
  - box: {size: [4, 1, 4], at: [0, 2.6, 2]}      # back panel of the shelf
  - box: {size: [10, 10, 1], at: [0, 0, -0.5]}   # shelf board, top at z = 0
physics:
  friction: {robot: 0.9, environment: 0.1}
  weight: [0, 0, -1, 0, 0, 0]
robot: {plugin: free_spheres, config: {fingers: 3, radius: 0.15, contact: patch}}
mechanics: {plugin: quasistatic}
task: {plugin: extrinsic_dexterity, config: {grasp_characteristic_length: 1.0}}
start: [0, 0, 2, 0, 0, 0, 1]
goal: [0, -4, 4, 0, 0, 0, 1]        # in front of the shelf, raised by 2
search:
  seed: 1
  time_budget_s: 5
  rrt:
    goal_threshold: 0.7
    extend_translation: 1.0
    extend_rotation_deg: 35
    bounds: {lower: [-1, -6, 0], upper: [1, 1, 12]}
  mcts: {level1_first_iterations: 5, level1_iterations: 3}
