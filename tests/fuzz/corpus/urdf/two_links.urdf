<?xml version="1.0"?>
<!-- A tiny URDF written for the fuzz seeds: two links, primitives only. -->
<robot name="tiny">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <link name="base">
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.1"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <link name="arm">
    <visual>
      <origin xyz="0 0 0.2"/>
      <geometry><box size="0.05 0.05 0.4"/></geometry>
      <material name="red"><color rgba="1 0 0 0.5"/></material>
    </visual>
    <visual><geometry><sphere radius="0.03"/></geometry></visual>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0 0 0.1" rpy="0 0 1.5708"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
