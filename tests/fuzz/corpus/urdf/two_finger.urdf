<?xml version="1.0"?>
<!-- A small test hand: an index finger (yaw + 3 flexion joints), a thumb (rotation, a prismatic slide, a flexion
     joint and a distal joint that mimics it) and an auxiliary link on a continuous joint that no finger moves. -->
<robot name="two_finger">
  <link name="palm">
    <collision><origin xyz="0 0 0"/><geometry><box size="0.06 0.04 0.02"/></geometry></collision>
    <visual><geometry><box size="0.06 0.04 0.02"/></geometry></visual>
  </link>

  <joint name="index_yaw" type="revolute">
    <parent link="palm"/><child link="index_base"/>
    <origin xyz="0.02 0 0.01"/><axis xyz="0 0 1"/>
    <limit lower="-0.4" upper="0.4" effort="1" velocity="1"/>
  </joint>
  <link name="index_base"/>
  <joint name="index_proximal" type="revolute">
    <parent link="index_base"/><child link="index_prox"/>
    <origin xyz="0 0 0.005"/><axis xyz="0 -1 0"/>
    <limit lower="-0.3" upper="1.5" effort="1" velocity="1"/>
  </joint>
  <link name="index_prox">
    <collision><origin xyz="0 0 0.02"/><geometry><cylinder radius="0.007" length="0.04"/></geometry></collision>
  </link>
  <joint name="index_middle" type="revolute">
    <parent link="index_prox"/><child link="index_mid"/>
    <origin xyz="0 0 0.04"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.6" effort="1" velocity="1"/>
  </joint>
  <link name="index_mid">
    <collision><origin xyz="0 0 0.015"/><geometry><cylinder radius="0.007" length="0.03"/></geometry></collision>
    <visual><origin xyz="0 0 0.015"/><geometry><mesh filename="part.stl" scale="0.001 0.001 0.001"/></geometry></visual>
  </link>
  <joint name="index_distal" type="revolute">
    <parent link="index_mid"/><child link="index_dist"/>
    <origin xyz="0 0 0.03"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.4" effort="1" velocity="1"/>
  </joint>
  <link name="index_dist">
    <collision><origin xyz="0 0 0.01"/><geometry><cylinder radius="0.006" length="0.02"/></geometry></collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_dist"/><child link="index_tip"/>
    <origin xyz="0 0 0.02"/>
  </joint>
  <link name="index_tip">
    <collision><geometry><sphere radius="0.008"/></geometry></collision>
  </link>

  <joint name="thumb_rotation" type="revolute">
    <parent link="palm"/><child link="thumb_base"/>
    <origin xyz="-0.02 0 0.01"/><axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="1" velocity="1"/>
  </joint>
  <link name="thumb_base"/>
  <joint name="thumb_slide" type="prismatic">
    <parent link="thumb_base"/><child link="thumb_slider"/>
    <origin xyz="0 0 0.005"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="0.02" effort="1" velocity="1"/>
  </joint>
  <link name="thumb_slider">
    <collision><origin xyz="0 0 0.015"/><geometry><box size="0.012 0.012 0.03"/></geometry></collision>
  </link>
  <joint name="thumb_middle" type="revolute">
    <parent link="thumb_slider"/><child link="thumb_mid"/>
    <origin xyz="0 0 0.03"/><axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.2" effort="1" velocity="1"/>
  </joint>
  <link name="thumb_mid">
    <collision><origin xyz="0 0 0.015"/><geometry><cylinder radius="0.007" length="0.03"/></geometry></collision>
  </link>
  <joint name="thumb_distal" type="revolute">
    <parent link="thumb_mid"/><child link="thumb_dist"/>
    <origin xyz="0 0 0.03"/><axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.3" effort="1" velocity="1"/>
    <mimic joint="thumb_middle" multiplier="0.8" offset="0.05"/>
  </joint>
  <link name="thumb_dist">
    <collision><origin xyz="0 0 0.01"/><geometry><cylinder radius="0.006" length="0.02"/></geometry></collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_dist"/><child link="thumb_tip"/>
    <origin xyz="0 0 0.02"/>
  </joint>
  <link name="thumb_tip">
    <collision><geometry><sphere radius="0.008"/></geometry></collision>
  </link>

  <joint name="aux" type="continuous">
    <parent link="palm"/><child link="aux_link"/>
    <origin xyz="0 0.03 0"/><axis xyz="0 0 1"/>
  </joint>
  <link name="aux_link">
    <collision><geometry><box size="0.01 0.01 0.01"/></geometry></collision>
  </link>
</robot>
#@ part.stl
solid tip
  facet normal 0 0 -1
    outer loop
      vertex -5 -5 -10
      vertex 5 -5 -10
      vertex 0 5 -10
    endloop
  endfacet
  facet normal 0 -1 0.5
    outer loop
      vertex -5 -5 -10
      vertex 0 0 10
      vertex 5 -5 -10
    endloop
  endfacet
  facet normal 1 0.5 0.2
    outer loop
      vertex 5 -5 -10
      vertex 0 0 10
      vertex 0 5 -10
    endloop
  endfacet
  facet normal -1 0.5 0.2
    outer loop
      vertex 0 5 -10
      vertex 0 0 10
      vertex -5 -5 -10
    endloop
  endfacet
endsolid tip
