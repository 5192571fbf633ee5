<?xml version="1.0"?>
<robot name="hand">
  <link name="palm">
    <collision><geometry><box size="0.04 0.04 0.02"/></geometry></collision>
  </link>
  <joint name="finger" type="prismatic">
    <parent link="palm"/><child link="tip"/>
    <origin xyz="0 0 0.05"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.02" effort="1" velocity="1"/>
  </joint>
  <link name="tip">
    <collision><geometry><sphere radius="0.01"/></geometry></collision>
  </link>
  <joint name="follow" type="revolute">
    <parent link="tip"/><child link="end"/>
    <origin xyz="0 0 0.02" rpy="0 0.3 0"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
    <mimic joint="finger" multiplier="2" offset="0.1"/>
  </joint>
  <link name="end"><visual><geometry><cylinder radius="0.01" length="0.02"/></geometry></visual></link>
</robot>
