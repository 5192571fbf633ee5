<?xml version="1.0"?>
<!-- A one-finger hand whose revolute joint has no <limit>: urdf_hand refuses it (tests/plugin_robustness.cmake). -->
<robot name="no_limits">
  <link name="palm"/>
  <joint name="finger_joint" type="revolute">
    <parent link="palm"/><child link="finger"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="finger"/>
  <joint name="tip_joint" type="fixed">
    <parent link="finger"/><child link="tip"/>
    <origin xyz="0 0 0.05"/>
  </joint>
  <link name="tip"/>
</robot>
