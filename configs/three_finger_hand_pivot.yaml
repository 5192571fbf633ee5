# Pivoting a box up against a wall with the shipped three-finger hand (configs/robots/three_finger_hand, 9 joints,
# URDF), mounted palm down above the table: the fingertips push the box's free end towards the wall and up until
# the box stands on its end. Task units are centimetres (the URDF is in metres: scale 100).
object:
  box: {size: [8, 6, 2.4]}
  surface_points: 150
  disabled_normal_directions: [[-1, 0, 0]]   # the end face at the wall (inward normal -x) cannot be touched
environment:
  - box: {size: [40, 40, 2], at: [0, 0, -1]}      # table, top at z = 0
  - box: {size: [2, 40, 12], at: [1, 0, 6]}       # wall, its face at x = 0
physics:
  friction: {robot: 0.8, environment: 0.3}
  weight: [0, 0, -1, 0, 0, 0]
  contact_threshold: 0.08    # 0.8 mm: the default 0.02 scaled with the task (the box is 4 times the unit-size one)
robot:
  plugin: urdf_hand
  config:
    urdf: robots/three_finger_hand/three_finger_hand.urdf
    base_pose: [-10, 0, 18, 0, 0, 1, 0]     # the palm's top face 20 cm above the table; its z points up
    scale: 100
    fingertips:    # touch: sphere (the default): any point of the 1 cm tip sphere touches; point is its centre
      # rest: a finger touching nothing opens outwards, its tip 7.4 cm out from the palm's axis and 14.9 cm below it
      - {link: finger_0_tip, radius: 0.01, model: patch, rest: [0, -0.8, 1.2]}
      - {link: finger_1_tip, radius: 0.01, model: patch, rest: [0, -0.8, 1.2]}
      - {link: finger_2_tip, radius: 0.01, model: patch, rest: [0, -0.8, 1.2]}
mechanics: {plugin: quasistatic}
task: {plugin: extrinsic_dexterity}
start: [-4, 0, 1.2, 0, 0, 0, 1]                       # lying flat, its +x end face on the wall
goal: [-1.2, 0, 4, 0, 0.7071068, 0, 0.7071068]        # standing on that end, +90 degrees about y
search:
  seed: 1
  time_budget_s: 10
  rrt:
    goal_bias: 0.95
    goal_threshold: 0.3
    translation_weight: 0.25   # 1 / 4, with the contact threshold: the pose metric of a unit-size task
    extend_translation: 2
    extend_rotation_deg: 120
    bounds: {lower: [-6, 0, 0], upper: [0, 0, 6]}    # y stays 0: the motion is planar
    refine_distance: 0.5     # Level 2 gets a state every 0.5: 37 of 40 seeds plan in 10 s, against 31 with 1
  mcts: {level1_first_iterations: 10, level1_iterations: 2, final_level2_first_iterations: 20}
