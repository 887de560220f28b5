<robot name="chain">
  <link name="l0"/>
  <link name="l1"><visual><geometry><mesh filename="package://tiny/meshes/l1.stl" scale="0.001 0.001 0.001"/></geometry></visual></link>
  <link name="l2"><visual><origin xyz="0.1 0 0" rpy="1.5708 0 0"/><geometry><mesh filename="l2.obj"/></geometry></visual></link>
  <link name="ee"/>
  <joint name="a" type="revolute"><parent link="l0"/><child link="l1"/><axis xyz="0 0 1"/></joint>
  <joint name="b" type="continuous"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.3"/><axis xyz="0 1 0"/></joint>
  <joint name="c" type="fixed"><parent link="l2"/><child link="ee"/><origin xyz="0 0 0.1"/></joint>
</robot>
