<?xml version="1.0"?>
<!-- Pioneer P3DX as in the paper (30 x 30 cm) with an URG laser. Plain URDF
     (no xacro). The simulator reads the base_link -> laser joint from here, so
     the laser pose has one source of truth; robot_state_publisher publishes it
     and rviz draws the links. base_link: centre of rotation, on the floor. -->
<robot name="p3dx">
  <material name="red"><color rgba="0.8 0.1 0.1 1.0"/></material>
  <material name="black"><color rgba="0.1 0.1 0.1 1.0"/></material>

  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.12" rpy="0 0 0"/>
      <geometry><box size="0.300 0.300 0.180"/></geometry>
      <material name="red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.12" rpy="0 0 0"/>
      <geometry><box size="0.300 0.300 0.180"/></geometry>
    </collision>
  </link>

  <!-- Hokuyo URG-04LX: 50 x 50 x 70 mm, scan plane 0.25 m above the floor. -->
  <link name="laser">
    <visual>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.050 0.050 0.070"/></geometry>
      <material name="black"/>
    </visual>
  </link>

  <joint name="base_link_to_laser" type="fixed">
    <parent link="base_link"/>
    <child link="laser"/>
    <origin xyz="0.100 0 0.250" rpy="0 0 0"/>
  </joint>
</robot>
