# Delta array: turn a long bar 90 degrees on a plate (appendix II-D). Five delta robots stand under the plate,
# their fingertips (spheres of radius 0.75) coming up through it; each reaches a cylinder of radius 2.4 and height
# 6 above its base. The bar lies across the array and the fingertips push its sides, relocating out along the
# contact normal, around the edge of the workspace and in again. Quasi-static; lengths in cm.
object:
  box: {size: [20, 2.5, 2.5]}
  surface_points: 100
  surface_points_plane: [0, 0, 1]        # points around the bar's sides at mid-height (the fingertips' reach)
environment:
  - box: {size: [100, 100, 1], at: [0, 0, -0.4999]}    # the plate, top at z = 0
physics:
  friction: {robot: 0.5, environment: 0.2}
  weight: [0, 0, -1, 0, 0, 0]
robot:
  plugin: delta_array
  config:
    finger_radius: 0.75
    workspace_radius: 2.4
    workspace_height: 6
    contact: patch
    locations:                           # the bottom centre of each workspace: two rows of a hexagonal grid
      - [4.3301, -3.75, 0]
      - [4.3301, -7.5, 0]
      - [4.3301, -11.25, 0]
      - [8.6602, -5.915, 0]
      - [8.6602, -9.665, 0]
mechanics: {plugin: quasistatic}
task: {plugin: extrinsic_dexterity}
start: [6.06214, -7.616, 1.25, 0, 0, 0.7071068, 0.7071068]   # along y, across the array
goal: [6.06214, -7.616, 1.25, 0, 0, 0, 1]                    # along x
search:
  seed: 1
  time_budget_s: 5
  rrt:
    max_samples: 50
    goal_bias: 1.0
    goal_threshold: 0.2
    extend_translation: 3
    extend_rotation_deg: 50
    bounds: {lower: [3, -15, 1.5], upper: [6, -6, 1.5]}
    rotation_axis: [0, 0, 1]
    refine_distance: 1.0
  mcts: {level1_first_iterations: 10, level1_iterations: 1, level2_first_iterations: 10, level2_iterations: 1,
         final_level2_first_iterations: 20, final_level2_iterations: 5}
