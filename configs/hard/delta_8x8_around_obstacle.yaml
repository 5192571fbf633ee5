# Delta array, 64 robots (8 x 8): carry a block from one side of the array to the other, around a square
# obstacle standing on the plate, its side a centimetre into the straight path. Quasi-static; lengths in cm.
object:
  box: {size: [3, 3, 2.5]}
  surface_points: 80
  surface_points_plane: [0, 0, 1]
environment:
  - box: {size: [100, 100, 1], at: [0, 0, -0.4999]}    # the plate, top at z = 0
  - box: {size: [4, 4, 4], at: [19.5, -17.5, 2]}        # the obstacle, its top side 1 cm into the straight path
physics:
  friction: {robot: 0.8, environment: 0.2}
  weight: [0, 0, -1, 0, 0, 0]
robot:
  plugin: delta_array
  config:
    finger_radius: 0.75
    workspace_radius: 2.4
    workspace_height: 6
    contact: patch
    locations: [   # 8 rows of 8 along y, 4.33 apart in x, alternate rows offset by half a spacing
      [4.3301, 0, 0], [4.3301, -3.75, 0], [4.3301, -7.5, 0], [4.3301, -11.25, 0],
      [4.3301, -15, 0], [4.3301, -18.75, 0], [4.3301, -22.5, 0], [4.3301, -26.25, 0],
      [8.6602, -1.875, 0], [8.6602, -5.625, 0], [8.6602, -9.375, 0], [8.6602, -13.125, 0],
      [8.6602, -16.875, 0], [8.6602, -20.625, 0], [8.6602, -24.375, 0], [8.6602, -28.125, 0],
      [12.9903, 0, 0], [12.9903, -3.75, 0], [12.9903, -7.5, 0], [12.9903, -11.25, 0],
      [12.9903, -15, 0], [12.9903, -18.75, 0], [12.9903, -22.5, 0], [12.9903, -26.25, 0],
      [17.3204, -1.875, 0], [17.3204, -5.625, 0], [17.3204, -9.375, 0], [17.3204, -13.125, 0],
      [17.3204, -16.875, 0], [17.3204, -20.625, 0], [17.3204, -24.375, 0], [17.3204, -28.125, 0],
      [21.6505, 0, 0], [21.6505, -3.75, 0], [21.6505, -7.5, 0], [21.6505, -11.25, 0],
      [21.6505, -15, 0], [21.6505, -18.75, 0], [21.6505, -22.5, 0], [21.6505, -26.25, 0],
      [25.9806, -1.875, 0], [25.9806, -5.625, 0], [25.9806, -9.375, 0], [25.9806, -13.125, 0],
      [25.9806, -16.875, 0], [25.9806, -20.625, 0], [25.9806, -24.375, 0], [25.9806, -28.125, 0],
      [30.3107, 0, 0], [30.3107, -3.75, 0], [30.3107, -7.5, 0], [30.3107, -11.25, 0],
      [30.3107, -15, 0], [30.3107, -18.75, 0], [30.3107, -22.5, 0], [30.3107, -26.25, 0],
      [34.6408, -1.875, 0], [34.6408, -5.625, 0], [34.6408, -9.375, 0], [34.6408, -13.125, 0],
      [34.6408, -16.875, 0], [34.6408, -20.625, 0], [34.6408, -24.375, 0], [34.6408, -28.125, 0]]
mechanics: {plugin: quasistatic}
task: {plugin: extrinsic_dexterity}
start: [12.5, -14, 1.25, 0, 0, 0, 1]
goal: [26.5, -14, 1.25, 0, 0, 0, 1]
search:
  seed: 1
  time_budget_s: 10
  rrt:
    max_samples: 100
    goal_bias: 0.8
    goal_threshold: 0.3
    extend_translation: 3
    extend_rotation_deg: 20
    bounds: {lower: [6, -27, 1.25], upper: [33, -1, 1.25]}
    rotation_axis: [0, 0, 1]
    feasibility: chain_contacts
    refine_distance: 1.0
  mcts: {level1_first_iterations: 10, level1_iterations: 1, level2_first_iterations: 40, level2_iterations: 5,
         final_level2_first_iterations: 20, final_level2_iterations: 5}
