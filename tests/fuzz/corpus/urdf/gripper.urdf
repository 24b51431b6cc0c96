<?xml version="1.0"?>
<!-- The thesis's parallel gripper (engine/gripper/gripper.hpp GripperParams): a 0.22 x 0.04 x 0.18 m
     palm of 1 kg and two 0.25 kg jaws on prismatic joints along the closing axis, coupled by a mimic
     joint (q = each pad surface's distance from the grasp centre, -5 mm .. 60 mm: 12 cm opening at
     most; -5 mm presses the foams together). Each jaw: a 16 x 16 cm pad on 5 mm of foam and an 8 mm
     backing plate running 11 cm past the pad to the palm. Frames: palm (root) on the mount face, z
     towards the fingertips; hand at the grasp centre (x along the pad columns, y towards the
     fingertips, z the closing axis from pad 0 to pad 1); pad_0 and pad_1 at each pad's centre on the
     undeformed foam surface, axes those of the hand. Pad 1's centre is 1 cm along hand x from pad 0's. -->
<robot name="thesis_gripper">
  <material name="palm_grey"><color rgba="0.35 0.37 0.42 1"/></material>
  <material name="foam_black"><color rgba="0.16 0.18 0.22 1"/></material>
  <material name="backing_steel"><color rgba="0.72 0.74 0.78 1"/></material>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00416667" ixy="0" ixz="0" iyy="0.00283333" iyz="0" izz="0.00673333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.18 0.22 0.04"/></geometry>
      <material name="palm_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.18 0.22 0.04"/></geometry>
    </collision>
  </link>
  <joint name="hand_joint" type="fixed">
    <parent link="palm"/>
    <child link="hand"/>
    <origin xyz="0 0 0.23" rpy="1.5707963267948966 0 1.5707963267948966"/>
  </joint>
  <link name="hand"/>
  <joint name="jaw_0_joint" type="prismatic">
    <parent link="palm"/>
    <child link="jaw_0"/>
    <origin xyz="0 -0.005 0.23" rpy="1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.005" upper="0.06" effort="200" velocity="0.5"/>
    <dynamics damping="25" friction="0"/>
  </joint>
  <link name="jaw_0">
    <inertial>
      <origin xyz="0 -0.04876 -0.00848" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.0015676" ixy="0" ixz="0" iyy="0.000605604" iyz="0" izz="0.00216617"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0025" rpy="0 0 0"/>
      <geometry><box size="0.16 0.16 0.005"/></geometry>
      <material name="foam_black"/>
    </visual>
    <visual>
      <origin xyz="0 -0.053 -0.009" rpy="0 0 0"/>
      <geometry><box size="0.17 0.274 0.008"/></geometry>
      <material name="backing_steel"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0025" rpy="0 0 0"/>
      <geometry><box size="0.16 0.16 0.005"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.053 -0.009" rpy="0 0 0"/>
      <geometry><box size="0.17 0.274 0.008"/></geometry>
    </collision>
  </link>
  <joint name="pad_0_joint" type="fixed">
    <parent link="jaw_0"/>
    <child link="pad_0"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="pad_0"/>
  <joint name="jaw_1_joint" type="prismatic">
    <parent link="palm"/>
    <child link="jaw_1"/>
    <origin xyz="0 0.005 0.23" rpy="1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.005" upper="0.06" effort="200" velocity="0.5"/>
    <dynamics damping="25" friction="0"/>
    <mimic joint="jaw_0_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="jaw_1">
    <inertial>
      <origin xyz="0 -0.04876 0.00848" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.0015676" ixy="0" ixz="0" iyy="0.000605604" iyz="0" izz="0.00216617"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0025" rpy="0 0 0"/>
      <geometry><box size="0.16 0.16 0.005"/></geometry>
      <material name="foam_black"/>
    </visual>
    <visual>
      <origin xyz="0 -0.053 0.009" rpy="0 0 0"/>
      <geometry><box size="0.17 0.274 0.008"/></geometry>
      <material name="backing_steel"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0025" rpy="0 0 0"/>
      <geometry><box size="0.16 0.16 0.005"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.053 0.009" rpy="0 0 0"/>
      <geometry><box size="0.17 0.274 0.008"/></geometry>
    </collision>
  </link>
  <joint name="pad_1_joint" type="fixed">
    <parent link="jaw_1"/>
    <child link="pad_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="pad_1"/>
</robot>
