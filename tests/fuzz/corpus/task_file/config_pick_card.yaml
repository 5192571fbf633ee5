# Pick up a thin card-like slab lying flat on a small table: two fingertips slide it over the table edge until
# it overhangs, then pinch it and lift it, ending upright beside the table (quasi-static, two patch fingers).
object:
  box: {size: [2, 2, 0.5]}
  surface_points: 100
environment:
  - box: {size: [4, 4, 0.2], at: [0, 0, -0.1]}   # the table, top face at z = 0
physics:
  friction: {robot: 0.7, environment: 0.2}
  weight: [0, 0, -0.1, 0, 0, 0]
robot: {plugin: free_spheres, config: {fingers: 2, radius: 0.15, contact: patch}}
mechanics: {plugin: quasistatic}
task: {plugin: extrinsic_dexterity, config: {grasp_characteristic_length: 0.25}}
start: [0, 0, 0.25, 0, 0, 0, 1]
goal: [2.5, 0, 1.5, 0, -0.7071068, 0, 0.7071068]   # lifted past the +x edge, turned -90 degrees about y
search:
  seed: 1
  time_budget_s: 5
  rrt:
    goal_threshold: 0.35
    extend_translation: 0.75
    extend_rotation_deg: 35
    rotation_weight: 0.4
    bounds: {lower: [-1, -1, 0], upper: [5, 1, 2]}
  mcts: {level1_first_iterations: 5, level1_iterations: 3}
