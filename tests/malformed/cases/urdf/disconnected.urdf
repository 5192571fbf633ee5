<?xml version="1.0"?>
<robot name="hand">
  <link name="palm">
    <collision><geometry><box size="0.04 0.04 0.02"/></geometry></collision>
  </link>
  <link name="tip">
    <collision><geometry><sphere radius="0.01"/></geometry></collision>
  </link>
</robot>
