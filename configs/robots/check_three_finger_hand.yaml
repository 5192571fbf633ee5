# The conformance checker's config of the urdf_hand robot with the three-finger gripper (ctest
# conformance.urdf_hand_three_finger_hand):
#   dexplan-plugin-check build/lib/dexplan/plugins/librobot_urdf_hand.so --config configs/robots/check_three_finger_hand.yaml
# The checker probes candidate contacts in cubes of half-size 0.05, 0.5, 5 and 50 around the world origin, most
# densely near it; the gripper hangs palm down with its mounting point 0.17 m above the origin, so that its
# fingertips, half-way through their joint ranges (z -0.17 in the palm frame, README.md), close around it.
# Paths are relative to this file.
urdf: three_finger_hand/three_finger_hand.urdf
base_pose: [0, 0, 0.17, 0, 0, 0, 1]
scale: 1.0
fingertips:
  - {link: finger_0_tip, point: [0, 0, 0], radius: 0.01, model: point}
  - {link: finger_1_tip, point: [0, 0, 0], radius: 0.01, model: point}
  - {link: finger_2_tip, point: [0, 0, 0], radius: 0.01, model: patch}
reach_samples: 5000
