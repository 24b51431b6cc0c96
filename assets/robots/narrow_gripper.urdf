<?xml version="1.0"?>
<!-- A second parallel gripper of another shape, to show nothing is tied to the thesis's geometry:
     narrow 3.6 cm fingers with 3 x 5 cm pads on 3 mm of foam, a 0.08 x 0.03 x 0.06 m palm of 0.4 kg,
     0.08 kg jaws coupled by a mimic joint (q = each pad surface's distance from the grasp centre,
     -3 mm .. 40 mm; jaw damping 2 N s/m: the drive's damping acts step by step, and light jaws squeezing a light
     tool between their foams oscillate at 1 kHz with more), fingers 6 cm
     long past the pads. Frames as in thesis_gripper.urdf (palm, hand,
     pad_0, pad_1); the pads face each other without offset. -->
<robot name="narrow_gripper">
  <material name="palm_grey"><color rgba="0.25 0.30 0.38 1"/></material>
  <material name="foam_black"><color rgba="0.10 0.10 0.12 1"/></material>
  <material name="backing_steel"><color rgba="0.80 0.80 0.82 1"/></material>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000243333" ixy="0" ixz="0" iyy="0.00015" iyz="0" izz="0.000333333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <geometry><box size="0.06 0.08 0.03"/></geometry>
      <material name="palm_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <geometry><box size="0.06 0.08 0.03"/></geometry>
    </collision>
  </link>
  <joint name="hand_joint" type="fixed">
    <parent link="palm"/>
    <child link="hand"/>
    <origin xyz="0 0 0.115" rpy="1.5707963267948966 0 1.5707963267948966"/>
  </joint>
  <link name="hand"/>
  <joint name="jaw_0_joint" type="prismatic">
    <parent link="palm"/>
    <child link="jaw_0"/>
    <origin xyz="0 -0 0.115" rpy="1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.003" upper="0.04" effort="200" velocity="0.5"/>
    <dynamics damping="2" friction="0"/>
  </joint>
  <link name="jaw_0">
    <inertial>
      <origin xyz="0 -0.021 -0.004125" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="8.69667e-05" ixy="0" ixz="0" iyy="8.96667e-06" iyz="0" izz="9.528e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0015" rpy="0 0 0"/>
      <geometry><box size="0.03 0.05 0.003"/></geometry>
      <material name="foam_black"/>
    </visual>
    <visual>
      <origin xyz="0 -0.028 -0.005" rpy="0 0 0"/>
      <geometry><box size="0.036 0.114 0.004"/></geometry>
      <material name="backing_steel"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0015" rpy="0 0 0"/>
      <geometry><box size="0.03 0.05 0.003"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.028 -0.005" rpy="0 0 0"/>
      <geometry><box size="0.036 0.114 0.004"/></geometry>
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
    <origin xyz="0 0 0.115" rpy="1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.003" upper="0.04" effort="200" velocity="0.5"/>
    <dynamics damping="2" friction="0"/>
    <mimic joint="jaw_0_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="jaw_1">
    <inertial>
      <origin xyz="0 -0.021 0.004125" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="8.69667e-05" ixy="0" ixz="0" iyy="8.96667e-06" iyz="0" izz="9.528e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0015" rpy="0 0 0"/>
      <geometry><box size="0.03 0.05 0.003"/></geometry>
      <material name="foam_black"/>
    </visual>
    <visual>
      <origin xyz="0 -0.028 0.005" rpy="0 0 0"/>
      <geometry><box size="0.036 0.114 0.004"/></geometry>
      <material name="backing_steel"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0015" rpy="0 0 0"/>
      <geometry><box size="0.03 0.05 0.003"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.028 0.005" rpy="0 0 0"/>
      <geometry><box size="0.036 0.114 0.004"/></geometry>
    </collision>
  </link>
  <joint name="pad_1_joint" type="fixed">
    <parent link="jaw_1"/>
    <child link="pad_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="pad_1"/>
</robot>
