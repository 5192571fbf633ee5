# Slide a cube 2 m along a wall with one fingertip: the wall on its +y side guides the cube, so the finger can push
# at an angle into the wall and still move it straight (quasi-dynamic, patch contact).
object:
  box: {size: [1, 1, 1]}
  surface_points: 100
  # fingers stay on the sides facing away from the wall: not on top, bottom, or the face on the wall
  disabled_normal_directions: [[0, 0, -1], [0, 0, 1], [0, -1, 0]]
environment:
  - box: {size: [8, 8, 1], at: [0, 0, -0.5]}     # floor, top at z = 0
  - box: {size: [8, 1, 1.5], at: [0, 1, 0.75]}   # wall along x, its face at y = 0.5
physics:
  friction: {robot: 0.8, environment: 0.3}
  weight: [0, 0, -1, 0, 0, 0]
robot: {plugin: free_spheres, config: {fingers: 1, radius: 0.1, contact: patch}}
mechanics: {plugin: quasidynamic}
task: {plugin: extrinsic_dexterity}
start: [-1, 0, 0.5, 0, 0, 0, 1]     # resting against the wall
goal: [1, 0, 0.5, 0, 0, 0, 1]
search:
  seed: 1
  time_budget_s: 5
  rrt:
    goal_bias: 0.9
    goal_threshold: 0.1
    extend_translation: 0.7
    bounds: {lower: [-2, -1, 0.5], upper: [2, 0, 0.5]}
    rotation_axis: [0, 0, 1]
  mcts: {level1_iterations: 1, level2_first_iterations: 10, level2_iterations: 1, final_level2_first_iterations: 20}
