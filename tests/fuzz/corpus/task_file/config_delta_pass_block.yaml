# Delta array: pass a block along the array (appendix II-D). Nine delta robots in two staggered rows stand under a
# plate; a block sits between the rows and is carried 12 cm along y, pinched between fingertips of the two rows,
# which hand it on from robot to robot as it leaves each one's workspace (a cylinder of radius 2.4 and height 6).
# Quasi-static; lengths in cm.
object:
  box: {size: [3, 4, 2.5]}
  surface_points: 80
  surface_points_plane: [0, 0, 1]
environment:
  - box: {size: [100, 100, 1], at: [0, 0, -0.4999]}    # the plate, top at z = 0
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
    locations:
      - [4.3301, 0, 0]
      - [4.3301, -3.75, 0]
      - [4.3301, -7.5, 0]
      - [4.3301, -11.25, 0]
      - [4.3301, -15, 0]
      - [8.6602, -1.875, 0]
      - [8.6602, -5.625, 0]
      - [8.6602, -9.375, 0]
      - [8.6602, -13.125, 0]
mechanics: {plugin: quasistatic}
task: {plugin: extrinsic_dexterity}
start: [6.4952, -1.5, 1.25, 0, 0, 0, 1]
goal: [6.4952, -13.5, 1.25, 0, 0, 0, 1]
search:
  seed: 1
  time_budget_s: 10
  rrt:
    max_samples: 100
    goal_bias: 0.8
    goal_threshold: 0.3
    extend_translation: 3
    extend_rotation_deg: 20
    bounds: {lower: [6.4952, -15, 1.25], upper: [6.4952, 0, 1.25]}
    rotation_axis: [0, 0, 1]
    refine_distance: 1.0
  mcts: {level1_first_iterations: 10, level1_iterations: 1, level2_first_iterations: 10, level2_iterations: 1,
         final_level2_first_iterations: 20, final_level2_iterations: 5}
