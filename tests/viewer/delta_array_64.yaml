# The viewer's 64-robot test (tests/viewer/browser_test.mjs): the block of configs/delta_pass_block.yaml passed
# 12 cm along y between two columns of an 8 x 8 array of delta robots (a hexagonal grid, as the original's array),
# on a 200 x 200 plate. The page must frame the block and the robots, not the plate, and keep its legend of 64
# fingers readable. Quasi-static; lengths in cm.
object:
  box: {size: [3, 4, 2.5]}
  surface_points: 80
  surface_points_plane: [0, 0, 1]
environment:
  - box: {size: [200, 200, 1], at: [15, -14, -0.4999]}    # the plate, top at z = 0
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
    locations:                           # 8 columns of 8, every other column shifted half a row
      - [0, 0, 0]
      - [0, -3.75, 0]
      - [0, -7.5, 0]
      - [0, -11.25, 0]
      - [0, -15, 0]
      - [0, -18.75, 0]
      - [0, -22.5, 0]
      - [0, -26.25, 0]
      - [4.3301, -1.875, 0]
      - [4.3301, -5.625, 0]
      - [4.3301, -9.375, 0]
      - [4.3301, -13.125, 0]
      - [4.3301, -16.875, 0]
      - [4.3301, -20.625, 0]
      - [4.3301, -24.375, 0]
      - [4.3301, -28.125, 0]
      - [8.6602, -0, 0]
      - [8.6602, -3.75, 0]
      - [8.6602, -7.5, 0]
      - [8.6602, -11.25, 0]
      - [8.6602, -15, 0]
      - [8.6602, -18.75, 0]
      - [8.6602, -22.5, 0]
      - [8.6602, -26.25, 0]
      - [12.9903, -1.875, 0]
      - [12.9903, -5.625, 0]
      - [12.9903, -9.375, 0]
      - [12.9903, -13.125, 0]
      - [12.9903, -16.875, 0]
      - [12.9903, -20.625, 0]
      - [12.9903, -24.375, 0]
      - [12.9903, -28.125, 0]
      - [17.3204, -0, 0]
      - [17.3204, -3.75, 0]
      - [17.3204, -7.5, 0]
      - [17.3204, -11.25, 0]
      - [17.3204, -15, 0]
      - [17.3204, -18.75, 0]
      - [17.3204, -22.5, 0]
      - [17.3204, -26.25, 0]
      - [21.6505, -1.875, 0]
      - [21.6505, -5.625, 0]
      - [21.6505, -9.375, 0]
      - [21.6505, -13.125, 0]
      - [21.6505, -16.875, 0]
      - [21.6505, -20.625, 0]
      - [21.6505, -24.375, 0]
      - [21.6505, -28.125, 0]
      - [25.9806, -0, 0]
      - [25.9806, -3.75, 0]
      - [25.9806, -7.5, 0]
      - [25.9806, -11.25, 0]
      - [25.9806, -15, 0]
      - [25.9806, -18.75, 0]
      - [25.9806, -22.5, 0]
      - [25.9806, -26.25, 0]
      - [30.3107, -1.875, 0]
      - [30.3107, -5.625, 0]
      - [30.3107, -9.375, 0]
      - [30.3107, -13.125, 0]
      - [30.3107, -16.875, 0]
      - [30.3107, -20.625, 0]
      - [30.3107, -24.375, 0]
      - [30.3107, -28.125, 0]
mechanics: {plugin: quasistatic}
task: {plugin: extrinsic_dexterity}
start: [15.1553, -1.5, 1.25, 0, 0, 0, 1]      # between columns 3 and 4
goal: [15.1553, -13.5, 1.25, 0, 0, 0, 1]
search:
  seed: 1
  time_budget_s: 30
  rrt:
    max_samples: 100
    goal_bias: 0.8
    goal_threshold: 0.3
    extend_translation: 3
    extend_rotation_deg: 20
    bounds: {lower: [15.1553, -15, 1.25], upper: [15.1553, 0, 1.25]}
    rotation_axis: [0, 0, 1]
    refine_distance: 1.0
  mcts: {level1_first_iterations: 10, level1_iterations: 1, level2_first_iterations: 10, level2_iterations: 1,
         final_level2_first_iterations: 20, final_level2_iterations: 5}
