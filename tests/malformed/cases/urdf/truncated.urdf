<?xml version="1.0"?>
<robot name="hand">
  <link name="palm">
    <collision><geometry><box size="0.04 0.04 0.02"/></geometry></collision>
  </link>
  <joint name="finger" type="revolute">
    <parent link="palm"/><child link="tip