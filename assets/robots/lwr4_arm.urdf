<?xml version="1.0"?>
<!-- A 7-DoF light-weight arm of the KUKA LWR 4 class, authored for Tactus from the published joint
     layout (no vendor files): seven revolute joints alternating about the vertical and a horizontal
     axis (A1 z, A2 -y, A3 z, A4 +y, A5 z, A6 -y, A7 z when the arm stands straight at q = 0), with
     the shoulder (A2) 0.31 m above the base, the elbow (A4) 0.40 m above the shoulder, the wrist (A6)
     0.39 m above the elbow and the flange 0.078 m beyond the wrist (1.178 m above the base at q = 0).
     Limits +-170 / 120 / 170 / 120 / 170 / 120 / 170 deg; 16 kg in all (base 2 kg), links as cylinders.
     The flange frame: z out of the flange, x and y those of the base at q = 0. docs/robots.md. -->
<robot name="lwr4_class_arm">
  <material name="arm_orange"><color rgba="0.93 0.45 0.12 1"/></material>
  <material name="arm_grey"><color rgba="0.55 0.57 0.60 1"/></material>
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.055" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.00446667" ixy="0" ixz="0" iyy="0.00446667" iyz="0" izz="0.0049"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.055" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.11"/></geometry>
      <material name="arm_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.055" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.11"/></geometry>
    </collision>
  </link>
  <joint name="a1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0.11" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" effort="176" velocity="1.91986"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="link_1">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.01143" ixy="0" ixz="0" iyy="0.01143" iyz="0" izz="0.00486"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
      <material name="arm_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="a2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.0944" upper="2.0944" effort="176" velocity="1.91986"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="link_2">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.01143" ixy="0" ixz="0" iyy="0.01143" iyz="0" izz="0.00486"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
      <material name="arm_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="a3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" effort="100" velocity="2.23402"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="link_3">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.0105833" ixy="0" ixz="0" iyy="0.0105833" iyz="0" izz="0.0045"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
      <material name="arm_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="a4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0944" upper="2.0944" effort="100" velocity="2.23402"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="link_4">
    <inertial>
      <origin xyz="0 0 0.0975" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.0098125" ixy="0" ixz="0" iyy="0.0098125" iyz="0" izz="0.00378125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0975" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.195"/></geometry>
      <material name="arm_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0975" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.195"/></geometry>
    </collision>
  </link>
  <joint name="a5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0 0 0.195" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" effort="100" velocity="3.56047"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="link_5">
    <inertial>
      <origin xyz="0 0 0.0975" rpy="0 0 0"/>
      <mass value="1.7"/>
      <inertia ixx="0.0066725" ixy="0" ixz="0" iyy="0.0066725" iyz="0" izz="0.00257125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0975" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.195"/></geometry>
      <material name="arm_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0975" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.195"/></geometry>
    </collision>
  </link>
  <joint name="a6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0 0 0.195" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.0944" upper="2.0944" effort="38" velocity="3.21141"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="link_6">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.00133333" ixy="0" ixz="0" iyy="0.00133333" iyz="0" izz="0.002"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.05"/></geometry>
      <material name="arm_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="a7" type="revolute">
    <parent link="link_6"/>
    <child link="link_7"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" effort="38" velocity="3.21141"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="link_7">
    <inertial>
      <origin xyz="0 0 0.014" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0001396" ixy="0" ixz="0" iyy="0.0001396" iyz="0" izz="0.00024"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.014" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.028"/></geometry>
      <material name="arm_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.014" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.028"/></geometry>
    </collision>
  </link>
  <joint name="flange_joint" type="fixed">
    <parent link="link_7"/>
    <child link="flange"/>
    <origin xyz="0 0 0.028" rpy="0 0 0"/>
  </joint>
  <link name="flange"/>
</robot>
