# Push a flat box with one fingertip across the floor and up onto a raised step (quasi-dynamic, patch contact). The
# step is 0.1 high, a fifth of the box's height: the finger tilts the box against the step's edge and slides
# it up and over, then pushes it on along the step.
object:
  box: {size: [1, 1, 0.5]}
  surface_points: 100
  disabled_normal_directions: [[0, 0, 1]]   # not from underneath
environment:
  - box: {size: [8, 8, 1], at: [0, 0, -0.5]}       # floor, top at z = 0
  - box: {size: [3, 8, 0.1], at: [2, 0, 0.05]}     # the step, its face at x = 0.5, top at z = 0.1
physics:
  friction: {robot: 0.8, environment: 0.5}
  weight: [0, 0, -1, 0, 0, 0]
robot: {plugin: free_spheres, config: {fingers: 1, radius: 0.04, contact: patch}}
mechanics: {plugin: quasidynamic}
task: {plugin: extrinsic_dexterity}
start: [-0.5, 0, 0.25, 0, 0, 0, 1]
goal: [1.4, 0, 0.35, 0, 0, 0, 1]                    # on the step, as it started
search:
  seed: 1
  time_budget_s: 5
  rrt:
    goal_bias: 0.8
    goal_threshold: 0.15
    extend_translation: 0.5
    extend_rotation_deg: 30
    bounds: {lower: [-1, 0, 0.2], upper: [2, 0, 0.9]}   # y stays 0: the motion is in the xz plane
    rotation_axis: [0, 1, 0]
    feasibility: keep_contacts
    refine_distance: 0.5
  mcts: {level1_first_iterations: 10, level1_iterations: 2, final_level2_first_iterations: 20}
