<?xml version="1.0"?>
<hand name="hand">
  <link name="palm">
    <collision><geometry><box size="0.04 0.04 0.02"/></geometry></collision>
  </link>
</hand>
