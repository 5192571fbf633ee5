# urdf_hand on a URDF whose revolute joint has no limits: a config error naming the joint.
urdf: urdf_no_limits.urdf
fingertips:
  - {link: tip, point: [0, 0, 0.01], radius: 0.01}
