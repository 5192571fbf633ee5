# DDHand: flip a flat square block over on the table (appendix II-C). The two-finger direct-drive hand hangs above
# the table and works in its xz plane; its rod fingertips pinch the block and pivot it 180 degrees about y on the
# table, checked with quasi-dynamic steps. Lengths in cm (the hand's model is in metres: scale 100).
object:
  box: {size: [3.4, 3.4, 1]}
  surface_points: 40
  surface_points_plane: [0, 1, 0]        # points on the block's outline in the hand's plane
  mass: 1
  inertia: [0.1, 0, 0, 0, 0, 0,  0, 0.1, 0, 0, 0, 0,  0, 0, 0.1, 0, 0, 0,
            0, 0, 0, 0.0167, 0, 0,  0, 0, 0, 0, 0.0167, 0,  0, 0, 0, 0, 0, 0.0167]
environment:
  - box: {size: [20, 20, 1], at: [0, 0, -0.5]}    # table, top at z = 0
physics:
  friction: {robot: 0.8, environment: 0.4}
  weight: [0, 0, -0.1, 0, 0, 0]
robot:
  plugin: ddhand
  config: {hand_pose: [0, 0, 8.3, 0, 0, 0, 1], finger_type: horizontal, scale: 100, relocation_distance: 0.8}
mechanics: {plugin: quasidynamic}
task: {plugin: extrinsic_dexterity}
start: [0, 0, 0.5, 0, 0, 0, 1]
goal: [0, 0, 0.5, 0, -1, 0, 0]                    # upside down
search:
  seed: 1
  time_budget_s: 5
  rrt:
    max_samples: 50
    goal_bias: 0.8
    goal_threshold: 0.5
    extend_translation: 0.5
    extend_rotation_deg: 120
    translation_weight: 0.5
    rotation_weight: 1
    bounds: {lower: [-1.7, 0, 0], upper: [1, 0, 3.5]}
    rotation_axis: [0, 1, 0]
    refine_distance: 0.1
  mcts: {level1_first_iterations: 10, level1_iterations: 1, level2_first_iterations: 20, level2_iterations: 5,
         final_level2_first_iterations: 20, final_level2_iterations: 5}
