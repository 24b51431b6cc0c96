<robot name="chain">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="a"><collision><geometry><cylinder radius="0.05" length="0.3"/></geometry></collision></link>
  <link name="b"><visual><geometry><sphere radius="0.04"/></geometry></visual></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><origin xyz="0 0 0.1" rpy="0 0.3 0"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="j2" type="continuous"><parent link="a"/><child link="b"/><axis xyz="1 0 0"/><mimic joint="j1" multiplier="-2" offset="0.1"/></joint>
</robot>
