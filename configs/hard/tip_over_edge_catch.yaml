# Tip a tall box over the edge of a table and catch it: the box stands upright 1.3 from the edge; two fingertips
# slide it to the edge and tip it about its bottom edge, let it pivot over the table's edge and catch it: the
# goal has it lying in the fingers' hold beside the table, below the table's top, off it altogether
# (quasi-static).
object:
  box: {size: [0.4, 0.5, 1.4]}
  surface_points: 120
environment:
  - box: {size: [4, 4, 1], at: [-2, 0, -0.5]}      # the table, top at z = 0, its edge at x = 0
physics:
  friction: {robot: 0.6, environment: 0.3}
  weight: [0, 0, -1, 0, 0, 0]
robot: {plugin: free_spheres, config: {fingers: 2, radius: 0.08, contact: patch}}
mechanics: {plugin: quasistatic}
task: {plugin: extrinsic_dexterity}
start: [-1.5, 0, 0.7, 0, 0, 0, 1]                        # upright, 1.3 from the edge
goal: [0.9, 0, -0.3, 0, 0.7071068, 0, 0.7071068]          # caught beside the table, lying, below its top
search:
  seed: 1
  time_budget_s: 5
  rrt:
    goal_bias: 0.8
    goal_threshold: 0.25
    extend_translation: 0.4
    extend_rotation_deg: 45
    bounds: {lower: [-2, 0, -0.5], upper: [1.3, 0, 1.2]}   # y stays 0: the motion is planar
    refine_distance: 0.5
  mcts: {level1_first_iterations: 10, level1_iterations: 2, final_level2_first_iterations: 20}
