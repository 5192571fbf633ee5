# Sliding a flat object to the table's edge to pick it, with the shipped three-finger hand
# (configs/robots/three_finger_hand, 9 joints, URDF) mounted palm down: the fingertips slide the object over the
# edge until it overhangs, then pinch it (on two opposite side faces, or from above and below) and lift it 1 cm
# clear of the table, its far end 7 cm past the edge. Task units are centimetres (the URDF is in metres: scale 100).
# Why 1 cm (dexplan bench, 8 seeds, 10 s): lifted 1 cm, 100 % plan, median 0.9 s; 2 cm, 38 %; 3.25 cm, 0 %: the
# higher the lift, the longer the object is carried in the air by a 3-joint finger pinch, and Level 2 finds no
# finger sequence whose links clear the object and each other all along (dexplan plan says so when it fails).
object:
  box: {size: [8, 6, 1.5]}
  surface_points: 150
environment:
  - box: {size: [24, 30, 2], at: [-4, 0, -1]}   # the table, top at z = 0, its +x edge at x = 8
physics:
  friction: {robot: 0.8, environment: 0.2}
  weight: [0, 0, -1, 0, 0, 0]
  contact_threshold: 0.08    # 0.8 mm: the default 0.02 scaled with the task (4 times the unit-size card)
robot:
  plugin: urdf_hand
  config:
    urdf: robots/three_finger_hand/three_finger_hand.urdf
    base_pose: [6, 0, 17, 0, 0, 0, 1]     # the palm's top face 17 cm above the table; its z points up
    scale: 100
    fingertips:    # touch: sphere (the default): any point of the 1 cm tip sphere touches; point is its centre
      # rest: a finger touching nothing opens outwards, its tip 7.4 cm out from the palm's axis and 14.9 cm below it
      - {link: finger_0_tip, radius: 0.01, model: patch, rest: [0, -0.8, 1.2]}
      - {link: finger_1_tip, radius: 0.01, model: patch, rest: [0, -0.8, 1.2]}
      - {link: finger_2_tip, radius: 0.01, model: patch, rest: [0, -0.8, 1.2]}
mechanics: {plugin: quasistatic}
task: {plugin: extrinsic_dexterity, config: {grasp_characteristic_length: 1}}
start: [2, 0, 0.75, 0, 0, 0, 1]
goal: [11, 0, 1.75, 0, 0, 0, 1]       # past the edge (it spans x 7 to 15), lifted 1 cm off the table
search:
  seed: 1
  time_budget_s: 10
  rrt:
    goal_threshold: 0.35
    translation_weight: 0.25   # 1 / 4, with the contact threshold: the pose metric of a unit-size task
    extend_translation: 3
    extend_rotation_deg: 35
    rotation_weight: 0.4
    bounds: {lower: [-2, -2, 0], upper: [14, 2, 8]}
  mcts: {level1_first_iterations: 5, level1_iterations: 3}
