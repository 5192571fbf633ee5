<?xml version="1.0"?>
<robot name="hand">
  <link name="palm">
    <collision><geometry><box size="0.04 0.04 0.02"/></geometry></collision>
  </link>
  <joint name="finger" type="revolute">
    <parent link="palm"/><child link="tip"/>
    <origin xyz="0 0 0.05"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="tip">
    <collision><geometry><sphere radius="0.01"/></geometry></collision>
    <visual><geometry><mesh filename="tip.stl" scale="2 2 2"/></geometry></visual>
  </link>
</robot>
