# In-hand rotation of a thin plate with three fingertips and no environment: a plate 0.8 x 0.5, 0.05 thick, held
# by its rim only, is turned by finger gaiting: as written, 135 degrees in its own plane; in the hard suite, from
# and to orientations drawn on SO(3) within 5 degrees. The rim leaves little room for the fingers and the regrasps
# (force closure, lower friction than inhand_3_fingers).
object:
  box: {size: [0.8, 0.5, 0.05]}
  surface_points: 120
  disabled_normal_directions: [[0, 0, 1], [0, 0, -1]]   # the rim only: not its faces
physics:
  friction: {robot: 0.5}
  weight: [0, 0, -0.1, 0, 0, 0]
robot:
  plugin: free_spheres
  config:
    fingers: 3
    radius: 0.05
    contact: patch
    # one box per finger, [xmin, xmax, ymin, ymax, zmin, zmax], about 120 degrees apart around z
    workspaces:
      - [-0.6, 0.6, 0.1, 0.8, -0.5, 0.5]     # +y
      - [0.05, 0.8, -0.8, 0.25, -0.5, 0.5]   # +x, -y
      - [-0.8, -0.05, -0.8, 0.25, -0.5, 0.5] # -x, -y
mechanics: {plugin: force_closure}
task: {plugin: inhand}
start: [0, 0, 0, 0, 0, 0, 1]
goal: [0, 0, 0, 0, 0, 0.9238795, 0.3826834]    # +135 degrees about z, same place
search:
  seed: 1
  time_budget_s: 5
  rrt:
    max_samples: 100
    goal_bias: 0.8
    goal_threshold: 0.08
    extend_translation: 0.1
    extend_rotation_deg: 20
    bounds: {lower: [-0.1, -0.1, -0.1], upper: [0.1, 0.1, 0.1]}
  mcts: {level1_iterations: 1, level2_first_iterations: 10, level2_iterations: 1, final_level2_first_iterations: 20}
