# Push a box with one fingertip into a pocket: three walls leave a slot 1.1 wide and 1 deep for a 0.9 box, which
# starts turned 15 degrees and off the slot's axis, so it must be straightened on the way in (the slot's walls and
# the finger do it). Quasi-dynamic, patch contact.
object:
  box: {size: [0.9, 0.9, 0.6]}
  surface_points: 100
  disabled_normal_directions: [[0, 0, -1], [0, 0, 1]]   # not from above or below
environment:
  - box: {size: [8, 8, 1], at: [0, 0, -0.5]}          # floor, top at z = 0
  - box: {size: [1.2, 1, 1], at: [1.6, 1.05, 0.5]}    # the slot's sides, their faces at y = +-0.55
  - box: {size: [1.2, 1, 1], at: [1.6, -1.05, 0.5]}
  - box: {size: [1, 3, 1], at: [2.65, 0, 0.5]}        # its back, the face at x = 2.15
physics:
  friction: {robot: 0.7, environment: 0.35}
  weight: [0, 0, -1, 0, 0, 0]
robot: {plugin: free_spheres, config: {fingers: 1, radius: 0.1, contact: patch}}
mechanics: {plugin: quasidynamic}
task: {plugin: extrinsic_dexterity}
start: [-0.8, 0.5, 0.3, 0, 0, 0.1305262, 0.9914449]   # turned 15 degrees about z
goal: [1.7, 0, 0.3, 0, 0, 0, 1]                        # in the slot, against its back
search:
  seed: 1
  time_budget_s: 5
  rrt:
    goal_bias: 0.8
    goal_threshold: 0.1
    extend_translation: 0.5
    extend_rotation_deg: 30
    bounds: {lower: [-1.5, -1, 0.3], upper: [1.7, 1.5, 0.3]}
    rotation_axis: [0, 0, 1]
  mcts: {level1_iterations: 1, level2_first_iterations: 10, level2_iterations: 1, final_level2_first_iterations: 20}
