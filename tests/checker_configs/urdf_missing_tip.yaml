# urdf_hand on the shipped three-finger gripper with a fingertip link it does not have: a config error naming it.
urdf: ../../configs/robots/three_finger_hand/three_finger_hand.urdf
fingertips:
  - {link: finger_0_tip, point: [0, 0, 0.01], radius: 0.01}
  - {link: finger_3_tip, point: [0, 0, 0.01], radius: 0.01}
