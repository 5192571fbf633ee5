# In-hand reorientation with the shipped four-finger hand (configs/robots/four_finger_hand, 16 joints, URDF): a
# 5 cm cube held in the air by the fingertips, in front of the palm, is turned 90 degrees about the world y axis by
# finger gaiting. The cube is held where the thumb's reach and the fingers' overlap: 8 cm out from the palm, 3 cm
# towards the thumb's side, 3 cm above the knuckles (further up, the thumb touches few points of the cube; see
# configs/robots/README.md). Task units are centimetres (the hand's URDF is in metres: scale 100). The hand's
# base frame is the world's: the palm faces +x, the fingers point up (+z), gravity is -z.
object:
  box: {size: [5, 5, 5]}
  surface_points: 150
physics:
  friction: {robot: 0.8}
  weight: [0, 0, -1, 0, 0, 0]
robot:
  plugin: urdf_hand
  config:
    urdf: robots/four_finger_hand/four_finger_hand.urdf
    base_pose: [0, 0, 0, 0, 0, 0, 1]
    scale: 100
    fingertips:    # touch: sphere (the default): any point of the 1.2 cm tip sphere touches; point is its centre
      - {link: index_tip, radius: 0.012, model: patch}
      - {link: middle_tip, radius: 0.012, model: patch}
      - {link: ring_tip, radius: 0.012, model: patch}
      - {link: thumb_tip, radius: 0.012, model: patch}
mechanics: {plugin: quasistatic}
task: {plugin: inhand}
start: [8, 3, 13, 0, 0, 0, 1]
goal: [8, 3, 13, 0, 0.7071068, 0, 0.7071068]    # +90 degrees about y, same place
search:
  seed: 1
  time_budget_s: 5
  rrt:
    max_samples: 100
    goal_bias: 0.8
    goal_threshold: 0.08
    extend_translation: 0.5
    extend_rotation_deg: 20
    bounds: {lower: [7, 2, 12], upper: [9, 4, 14]}
  mcts: {level1_iterations: 1, level2_first_iterations: 10, level2_iterations: 1, final_level2_first_iterations: 20}
