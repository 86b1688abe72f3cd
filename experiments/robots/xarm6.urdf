<?xml version="1.0"?>
<!-- The kinematics of pybullet_data/xarm/xarm6_robot.urdf (pybullet 3.2.7, SHA-256 75cb499d5b5c9cfce0d89c8430b391fca88abd9d95037706853a5bea69722ac2),
     extracted by experiments/robots/extract.py: links, and joints' type, parent,
     child, origin, axis and limits only. Licence of the source: none stated in the file or beside it; distributed in the pybullet wheel, whose package licence is zlib. -->
<robot name="xarm6">
  <link name="world" />
  <link name="link_base" />
  <link name="link1" />
  <link name="link2" />
  <link name="link3" />
  <link name="link4" />
  <link name="link5" />
  <link name="link6" />
  <joint name="world_joint" type="fixed">
    <parent link="world" />
    <child link="link_base" />
    <origin rpy="0 0 0" xyz="0 0 0" />
  </joint>
  <joint name="joint1" type="revolute">
    <parent link="link_base" />
    <child link="link1" />
    <origin rpy="0 0 0" xyz="0 0 0.267" />
    <axis xyz="0 0 1" />
    <limit effort="50.0" lower="-6.28318530718" upper="6.28318530718" velocity="3.14" />
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1" />
    <child link="link2" />
    <origin rpy="-1.5708 0 0" xyz="0 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="50.0" lower="-2.059" upper="2.0944" velocity="3.14" />
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="link2" />
    <child link="link3" />
    <origin rpy="0 0 0" xyz="0.0535 -0.2845 0" />
    <axis xyz="0 0 1" />
    <limit effort="32.0" lower="-3.927" upper="0.19198" velocity="3.14" />
  </joint>
  <joint name="joint4" type="revolute">
    <parent link="link3" />
    <child link="link4" />
    <origin rpy="-1.5708 0 0" xyz="0.0775 0.3425 0" />
    <axis xyz="0 0 1" />
    <limit effort="32.0" lower="-6.28318530718" upper="6.28318530718" velocity="3.14" />
  </joint>
  <joint name="joint5" type="revolute">
    <parent link="link4" />
    <child link="link5" />
    <origin rpy="1.5708 0 0" xyz="0 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="32.0" lower="-1.69297" upper="3.14159265359" velocity="3.14" />
  </joint>
  <joint name="joint6" type="revolute">
    <parent link="link5" />
    <child link="link6" />
    <origin rpy="-1.5708 0 0" xyz="0.076 0.097 0" />
    <axis xyz="0 0 1" />
    <limit effort="20.0" lower="-6.28318530718" upper="6.28318530718" velocity="3.14" />
  </joint>
</robot>
