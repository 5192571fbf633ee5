# The conformance checker's config of the urdf_hand robot with the four-finger hand (ctest
# conformance.urdf_hand_four_finger_hand):
#   dexplan-plugin-check build/lib/dexplan/plugins/librobot_urdf_hand.so --config configs/robots/check_four_finger_hand.yaml
# The checker probes candidate contacts in cubes of half-size 0.05, 0.5, 5 and 50 around the world origin, most
# densely near it; the palm is placed so that the fingertips, half-way through their joint ranges (about
# x 0.11, z 0.14 in the palm frame, README.md), are around the origin. Paths are relative to this file.
urdf: four_finger_hand/four_finger_hand.urdf
base_pose: [-0.1, 0, -0.14, 0, 0, 0, 1]
scale: 1.0
fingertips:
  - {link: index_tip, point: [0, 0, 0], radius: 0.012, model: point}
  - {link: middle_tip, point: [0, 0, 0], radius: 0.012, model: point}
  - {link: ring_tip, point: [0, 0, 0], radius: 0.012, model: point}
  - {link: thumb_tip, point: [0, 0, 0], radius: 0.012, model: patch}
reach_samples: 5000
