<?xml version="1.0"?>
<!--
  dexplan's four-finger hand: 16 revolute joints, written by configs/robots/make_hands.py (do not edit;
  change the script and run it). Dimensions are like a common research hand (the Allegro Hand's published
  ones); see configs/robots/README.md.

  Base frame (the root link, palm): origin at the middle of the wrist edge of the palm; +z along the fingers
  (wrist to knuckles), +x out of the palm's face (the fingers flex towards +x), +y towards the index finger
  and the thumb. Fingers: joint 0 abduction (about the palm's normal x), joints 1-3 flexion (about y, positive
  closes towards the palm's face). Thumb: joint 0 turns it from lying along +y (0 rad) to pointing out of
  the palm's face (pi/2), about -z; joints 1-3 flex it towards the fingers.
  Every link extends along its own +z. Collision geometry: primitives; visual: meshes/*.stl (rounder).
-->
<robot name="four_finger_hand">

  <material name="palm"><color rgba="0.25 0.27 0.3 1"/></material>
  <material name="link"><color rgba="0.55 0.58 0.62 1"/></material>
  <material name="tip"><color rgba="0.92 0.92 0.88 1"/></material>

  <!-- palm: 0.03 x 0.1 x 0.1 m (thick x wide x tall), the wrist at z 0, the knuckles at z 0.1 -->
  <link name="palm">
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/palm.stl"/></geometry>
      <material name="palm"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.03 0.1 0.1"/></geometry>
    </collision>
  </link>

  <!-- ===== index finger: on the knuckle edge at y 0.045 m ===== -->
  <!-- index joint 0: abduction, about the palm's normal -->
  <joint name="index_joint_0" type="revolute">
    <parent link="palm"/>
    <child link="index_link_0"/>
    <origin xyz="0 0.045 0.1" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="0.7" velocity="6"/>
  </joint>
  <!-- index knuckle, 0.016 m along its z -->
  <link name="index_link_0">
    <visual>
      <origin xyz="0 0 0.008" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/finger_link_0.stl"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.008" rpy="0 0 0"/>
      <geometry><box size="0.019 0.019 0.016"/></geometry>
    </collision>
  </link>
  <!-- index joint 1: flexion, positive closes towards the palm's face -->
  <joint name="index_joint_1" type="revolute">
    <parent link="index_link_0"/>
    <child link="index_link_1"/>
    <origin xyz="0 0 0.016" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.6" effort="0.7" velocity="6"/>
  </joint>
  <!-- index phalanx 1, 0.054 m from joint 1 to joint 2 -->
  <link name="index_link_1">
    <visual>
      <origin xyz="0 0 0.027" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/finger_link_1.stl"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.027" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.054"/></geometry>
    </collision>
  </link>
  <!-- index joint 2: flexion, positive closes towards the palm's face -->
  <joint name="index_joint_2" type="revolute">
    <parent link="index_link_1"/>
    <child link="index_link_2"/>
    <origin xyz="0 0 0.054" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.6" effort="0.7" velocity="6"/>
  </joint>
  <!-- index phalanx 2, 0.038 m from joint 2 to joint 3 -->
  <link name="index_link_2">
    <visual>
      <origin xyz="0 0 0.019" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/finger_link_2.stl"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.019" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.038"/></geometry>
    </collision>
  </link>
  <!-- index joint 3: flexion, positive closes towards the palm's face -->
  <joint name="index_joint_3" type="revolute">
    <parent link="index_link_2"/>
    <child link="index_link_3"/>
    <origin xyz="0 0 0.038" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.6" effort="0.7" velocity="6"/>
  </joint>
  <!-- index distal phalanx, 0.044 m from joint 3 to the fingertip's centre -->
  <link name="index_link_3">
    <visual>
      <origin xyz="0 0 0.022" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/finger_link_3.stl"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.022" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.044"/></geometry>
    </collision>
  </link>
  <!-- index fingertip: fixed at the end of the distal phalanx -->
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_link_3"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.044" rpy="0 0 0"/>
  </joint>
  <!-- index fingertip: a sphere of radius 0.012 m about the link's origin -->
  <link name="index_tip">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/fingertip.stl"/></geometry>
      <material name="tip"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>

  <!-- ===== middle finger: on the knuckle edge at y 0 m ===== -->
  <!-- middle joint 0: abduction, about the palm's normal -->
  <joint name="middle_joint_0" type="revolute">
    <parent link="palm"/>
    <child link="middle_link_0"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="0.7" velocity="6"/>
  </joint>
  <!-- middle knuckle, 0.016 m along its z -->
  <link name="middle_link_0">
    <visual>
      <origin xyz="0 0 0.008" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/finger_link_0.stl"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.008" rpy="0 0 0"/>
      <geometry><box size="0.019 0.019 0.016"/></geometry>
    </collision>
  </link>
  <!-- middle joint 1: flexion, positive closes towards the palm's face -->
  <joint name="middle_joint_1" type="revolute">
    <parent link="middle_link_0"/>
    <child link="middle_link_1"/>
    <origin xyz="0 0 0.016" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.6" effort="0.7" velocity="6"/>
  </joint>
  <!-- middle phalanx 1, 0.054 m from joint 1 to joint 2 -->
  <link name="middle_link_1">
    <visual>
      <origin xyz="0 0 0.027" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/finger_link_1.stl"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.027" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.054"/></geometry>
    </collision>
  </link>
  <!-- middle joint 2: flexion, positive closes towards the palm's face -->
  <joint name="middle_joint_2" type="revolute">
    <parent link="middle_link_1"/>
    <child link="middle_link_2"/>
    <origin xyz="0 0 0.054" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.6" effort="0.7" velocity="6"/>
  </joint>
  <!-- middle phalanx 2, 0.038 m from joint 2 to joint 3 -->
  <link name="middle_link_2">
    <visual>
      <origin xyz="0 0 0.019" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/finger_link_2.stl"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.019" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.038"/></geometry>
    </collision>
  </link>
  <!-- middle joint 3: flexion, positive closes towards the palm's face -->
  <joint name="middle_joint_3" type="revolute">
    <parent link="middle_link_2"/>
    <child link="middle_link_3"/>
    <origin xyz="0 0 0.038" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.6" effort="0.7" velocity="6"/>
  </joint>
  <!-- middle distal phalanx, 0.044 m from joint 3 to the fingertip's centre -->
  <link name="middle_link_3">
    <visual>
      <origin xyz="0 0 0.022" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/finger_link_3.stl"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.022" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.044"/></geometry>
    </collision>
  </link>
  <!-- middle fingertip: fixed at the end of the distal phalanx -->
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_link_3"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.044" rpy="0 0 0"/>
  </joint>
  <!-- middle fingertip: a sphere of radius 0.012 m about the link's origin -->
  <link name="middle_tip">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/fingertip.stl"/></geometry>
      <material name="tip"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>

  <!-- ===== ring finger: on the knuckle edge at y -0.045 m ===== -->
  <!-- ring joint 0: abduction, about the palm's normal -->
  <joint name="ring_joint_0" type="revolute">
    <parent link="palm"/>
    <child link="ring_link_0"/>
    <origin xyz="0 -0.045 0.1" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="0.7" velocity="6"/>
  </joint>
  <!-- ring knuckle, 0.016 m along its z -->
  <link name="ring_link_0">
    <visual>
      <origin xyz="0 0 0.008" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/finger_link_0.stl"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.008" rpy="0 0 0"/>
      <geometry><box size="0.019 0.019 0.016"/></geometry>
    </collision>
  </link>
  <!-- ring joint 1: flexion, positive closes towards the palm's face -->
  <joint name="ring_joint_1" type="revolute">
    <parent link="ring_link_0"/>
    <child link="ring_link_1"/>
    <origin xyz="0 0 0.016" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.6" effort="0.7" velocity="6"/>
  </joint>
  <!-- ring phalanx 1, 0.054 m from joint 1 to joint 2 -->
  <link name="ring_link_1">
    <visual>
      <origin xyz="0 0 0.027" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/finger_link_1.stl"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.027" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.054"/></geometry>
    </collision>
  </link>
  <!-- ring joint 2: flexion, positive closes towards the palm's face -->
  <joint name="ring_joint_2" type="revolute">
    <parent link="ring_link_1"/>
    <child link="ring_link_2"/>
    <origin xyz="0 0 0.054" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.6" effort="0.7" velocity="6"/>
  </joint>
  <!-- ring phalanx 2, 0.038 m from joint 2 to joint 3 -->
  <link name="ring_link_2">
    <visual>
      <origin xyz="0 0 0.019" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/finger_link_2.stl"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.019" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.038"/></geometry>
    </collision>
  </link>
  <!-- ring joint 3: flexion, positive closes towards the palm's face -->
  <joint name="ring_joint_3" type="revolute">
    <parent link="ring_link_2"/>
    <child link="ring_link_3"/>
    <origin xyz="0 0 0.038" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.6" effort="0.7" velocity="6"/>
  </joint>
  <!-- ring distal phalanx, 0.044 m from joint 3 to the fingertip's centre -->
  <link name="ring_link_3">
    <visual>
      <origin xyz="0 0 0.022" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/finger_link_3.stl"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.022" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.044"/></geometry>
    </collision>
  </link>
  <!-- ring fingertip: fixed at the end of the distal phalanx -->
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_link_3"/>
    <child link="ring_tip"/>
    <origin xyz="0 0 0.044" rpy="0 0 0"/>
  </joint>
  <!-- ring fingertip: a sphere of radius 0.012 m about the link's origin -->
  <link name="ring_tip">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/fingertip.stl"/></geometry>
      <material name="tip"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>

  <!-- ===== thumb: in front of the palm's face, on the index side, near the wrist ===== -->
  <!-- thumb joint 0: rotation, about the palm's -z: opposes the thumb to the fingers -->
  <joint name="thumb_joint_0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_link_0"/>
    <origin xyz="0.025 0.02 0.03" rpy="0 -1.570796327 -1.570796327"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0.3" upper="1.5" effort="0.7" velocity="6"/>
  </joint>
  <!-- thumb knuckle, 0.02 m along its z -->
  <link name="thumb_link_0">
    <visual>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/thumb_link_0.stl"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.019 0.019 0.02"/></geometry>
    </collision>
  </link>
  <!-- thumb joint 1: flexion, positive bends the thumb towards the fingers -->
  <joint name="thumb_joint_1" type="revolute">
    <parent link="thumb_link_0"/>
    <child link="thumb_link_1"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.6" effort="0.7" velocity="6"/>
  </joint>
  <!-- thumb phalanx 1, 0.05 m from joint 1 to joint 2 -->
  <link name="thumb_link_1">
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/thumb_link_1.stl"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.05"/></geometry>
    </collision>
  </link>
  <!-- thumb joint 2: flexion, positive bends the thumb towards the fingers -->
  <joint name="thumb_joint_2" type="revolute">
    <parent link="thumb_link_1"/>
    <child link="thumb_link_2"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.6" effort="0.7" velocity="6"/>
  </joint>
  <!-- thumb phalanx 2, 0.044 m from joint 2 to joint 3 -->
  <link name="thumb_link_2">
    <visual>
      <origin xyz="0 0 0.022" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/thumb_link_2.stl"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.022" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.044"/></geometry>
    </collision>
  </link>
  <!-- thumb joint 3: flexion, positive bends the thumb towards the fingers -->
  <joint name="thumb_joint_3" type="revolute">
    <parent link="thumb_link_2"/>
    <child link="thumb_link_3"/>
    <origin xyz="0 0 0.044" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.6" effort="0.7" velocity="6"/>
  </joint>
  <!-- thumb distal phalanx, 0.04 m from joint 3 to the fingertip's centre -->
  <link name="thumb_link_3">
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/thumb_link_3.stl"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.04"/></geometry>
    </collision>
  </link>
  <!-- thumb fingertip: fixed at the end of the distal phalanx -->
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_link_3"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.04" rpy="0 0 0"/>
  </joint>
  <!-- thumb fingertip: a sphere of radius 0.012 m about the link's origin -->
  <link name="thumb_tip">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/fingertip.stl"/></geometry>
      <material name="tip"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>

</robot>
