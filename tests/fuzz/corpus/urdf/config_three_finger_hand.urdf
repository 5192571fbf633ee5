<?xml version="1.0"?>
<!--
  dexplan's three-finger gripper: 9 revolute joints, written by configs/robots/make_hands.py (do not edit;
  change the script and run it); see configs/robots/README.md.

  Mounted palm down above a table. Base frame (the root link, palm): origin at the centre of the palm's top
  face, +z up; the palm is a disc below it, and the fingers hang from its underside along -z, at 0, 120 and
  240 degrees about z (finger_0 on +x). Per finger, in its own frame (z down along the finger, x towards the
  palm's axis): joint 0 swings the finger sideways (about x), joints 1 and 2 flex it (about y, positive
  closes inwards). Every link extends along its own +z. Collision geometry: primitives; visual:
  meshes/*.stl (rounder).
-->
<robot name="three_finger_hand">

  <material name="palm"><color rgba="0.25 0.27 0.3 1"/></material>
  <material name="link"><color rgba="0.55 0.58 0.62 1"/></material>
  <material name="tip"><color rgba="0.92 0.92 0.88 1"/></material>

  <!-- palm: a disc of radius 0.06 m, 0.03 m high, below the base frame -->
  <link name="palm">
    <visual>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <geometry><mesh filename="cube.stl"/></geometry>
      <material name="palm"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.03"/></geometry>
    </collision>
  </link>

  <!-- ===== finger_0: at 0 degrees about z, 0.045 m from the palm's axis ===== -->
  <!-- finger_0 joint 0: sideways swing, about the finger's inward x -->
  <joint name="finger_0_joint_0" type="revolute">
    <parent link="palm"/>
    <child link="finger_0_link_0"/>
    <origin xyz="0.045 0 -0.03" rpy="3.141592654 0 3.141592654"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="2" velocity="6"/>
  </joint>
  <!-- finger_0 knuckle, 0.02 m along its z -->
  <link name="finger_0_link_0">
    <visual>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><mesh filename="cube.stl"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.02"/></geometry>
    </collision>
  </link>
  <!-- finger_0 joint 1: flexion, positive closes inwards -->
  <joint name="finger_0_joint_1" type="revolute">
    <parent link="finger_0_link_0"/>
    <child link="finger_0_link_1"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="1" effort="2" velocity="6"/>
  </joint>
  <!-- finger_0 phalanx 1, 0.07 m from joint 1 to joint 2 -->
  <link name="finger_0_link_1">
    <visual>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <geometry><mesh filename="cube.stl"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.07"/></geometry>
    </collision>
  </link>
  <!-- finger_0 joint 2: flexion, positive closes inwards -->
  <joint name="finger_0_joint_2" type="revolute">
    <parent link="finger_0_link_1"/>
    <child link="finger_0_link_2"/>
    <origin xyz="0 0 0.07" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="1.2" effort="2" velocity="6"/>
  </joint>
  <!-- finger_0 distal phalanx, 0.055 m from joint 2 to the fingertip's centre -->
  <link name="finger_0_link_2">
    <visual>
      <origin xyz="0 0 0.0275" rpy="0 0 0"/>
      <geometry><mesh filename="cube.stl"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0275" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.055"/></geometry>
    </collision>
  </link>
  <!-- finger_0 fingertip: fixed at the end of the distal phalanx -->
  <joint name="finger_0_tip_joint" type="fixed">
    <parent link="finger_0_link_2"/>
    <child link="finger_0_tip"/>
    <origin xyz="0 0 0.055" rpy="0 0 0"/>
  </joint>
  <!-- finger_0 fingertip: a sphere of radius 0.01 m about the link's origin -->
  <link name="finger_0_tip">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="cube.stl"/></geometry>
      <material name="tip"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
  </link>

  <!-- ===== finger_1: at 120 degrees about z, 0.045 m from the palm's axis ===== -->
  <!-- finger_1 joint 0: sideways swing, about the finger's inward x -->
  <joint name="finger_1_joint_0" type="revolute">
    <parent link="palm"/>
    <child link="finger_1_link_0"/>
    <origin xyz="-0.0225 0.038971143 -0.03" rpy="3.141592654 0 -1.047197551"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="2" velocity="6"/>
  </joint>
  <!-- finger_1 knuckle, 0.02 m along its z -->
  <link name="finger_1_link_0">
    <visual>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><mesh filename="cube.stl"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.02"/></geometry>
    </collision>
  </link>
  <!-- finger_1 joint 1: flexion, positive closes inwards -->
  <joint name="finger_1_joint_1" type="revolute">
    <parent link="finger_1_link_0"/>
    <child link="finger_1_link_1"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="1" effort="2" velocity="6"/>
  </joint>
  <!-- finger_1 phalanx 1, 0.07 m from joint 1 to joint 2 -->
  <link name="finger_1_link_1">
    <visual>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <geometry><mesh filename="cube.stl"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.07"/></geometry>
    </collision>
  </link>
  <!-- finger_1 joint 2: flexion, positive closes inwards -->
  <joint name="finger_1_joint_2" type="revolute">
    <parent link="finger_1_link_1"/>
    <child link="finger_1_link_2"/>
    <origin xyz="0 0 0.07" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="1.2" effort="2" velocity="6"/>
  </joint>
  <!-- finger_1 distal phalanx, 0.055 m from joint 2 to the fingertip's centre -->
  <link name="finger_1_link_2">
    <visual>
      <origin xyz="0 0 0.0275" rpy="0 0 0"/>
      <geometry><mesh filename="cube.stl"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0275" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.055"/></geometry>
    </collision>
  </link>
  <!-- finger_1 fingertip: fixed at the end of the distal phalanx -->
  <joint name="finger_1_tip_joint" type="fixed">
    <parent link="finger_1_link_2"/>
    <child link="finger_1_tip"/>
    <origin xyz="0 0 0.055" rpy="0 0 0"/>
  </joint>
  <!-- finger_1 fingertip: a sphere of radius 0.01 m about the link's origin -->
  <link name="finger_1_tip">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="cube.stl"/></geometry>
      <material name="tip"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
  </link>

  <!-- ===== finger_2: at 240 degrees about z, 0.045 m from the palm's axis ===== -->
  <!-- finger_2 joint 0: sideways swing, about the finger's inward x -->
  <joint name="finger_2_joint_0" type="revolute">
    <parent link="palm"/>
    <child link="finger_2_link_0"/>
    <origin xyz="-0.0225 -0.038971143 -0.03" rpy="3.141592654 0 1.047197551"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="2" velocity="6"/>
  </joint>
  <!-- finger_2 knuckle, 0.02 m along its z -->
  <link name="finger_2_link_0">
    <visual>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><mesh filename="cube.stl"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.016 0.016 0.02"/></geometry>
    </collision>
  </link>
  <!-- finger_2 joint 1: flexion, positive closes inwards -->
  <joint name="finger_2_joint_1" type="revolute">
    <parent link="finger_2_link_0"/>
    <child link="finger_2_link_1"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="1" effort="2" velocity="6"/>
  </joint>
  <!-- finger_2 phalanx 1, 0.07 m from joint 1 to joint 2 -->
  <link name="finger_2_link_1">
    <visual>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <geometry><mesh filename="cube.stl"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.07"/></geometry>
    </collision>
  </link>
  <!-- finger_2 joint 2: flexion, positive closes inwards -->
  <joint name="finger_2_joint_2" type="revolute">
    <parent link="finger_2_link_1"/>
    <child link="finger_2_link_2"/>
    <origin xyz="0 0 0.07" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="1.2" effort="2" velocity="6"/>
  </joint>
  <!-- finger_2 distal phalanx, 0.055 m from joint 2 to the fingertip's centre -->
  <link name="finger_2_link_2">
    <visual>
      <origin xyz="0 0 0.0275" rpy="0 0 0"/>
      <geometry><mesh filename="cube.stl"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0275" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.055"/></geometry>
    </collision>
  </link>
  <!-- finger_2 fingertip: fixed at the end of the distal phalanx -->
  <joint name="finger_2_tip_joint" type="fixed">
    <parent link="finger_2_link_2"/>
    <child link="finger_2_tip"/>
    <origin xyz="0 0 0.055" rpy="0 0 0"/>
  </joint>
  <!-- finger_2 fingertip: a sphere of radius 0.01 m about the link's origin -->
  <link name="finger_2_tip">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="cube.stl"/></geometry>
      <material name="tip"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
  </link>

</robot>
