<?xml version="1.0"?>
<!-- A six-joint arm for screwkin's examples (written for this project, MIT OR Apache-2.0):
     a base yaw, shoulder and elbow pitch, and a wrist of three axes meeting at a point.
     Lengths in metres, angles in radians. Kinematics only: no inertia, no geometry. -->
<robot name="arm6">
  <link name="base"/>
  <link name="shoulder_link"/>
  <link name="upper_arm"/>
  <link name="forearm"/>
  <link name="wrist_1"/>
  <link name="wrist_2"/>
  <link name="wrist_3"/>
  <link name="tool"/>
  <joint name="base_yaw" type="revolute">
    <parent link="base"/> <child link="shoulder_link"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/> <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="1" velocity="1"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="shoulder_link"/> <child link="upper_arm"/>
    <origin xyz="0 0.1 0" rpy="0 0 0"/> <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="1" velocity="1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/> <child link="forearm"/>
    <origin xyz="0 -0.08 0.4" rpy="0 0 0"/> <axis xyz="0 1 0"/>
    <limit lower="-2.8" upper="2.8" effort="1" velocity="1"/>
  </joint>
  <joint name="wrist_pitch" type="revolute">
    <parent link="forearm"/> <child link="wrist_1"/>
    <origin xyz="0 0 0.35" rpy="0 0 0"/> <axis xyz="0 1 0"/>
    <limit lower="-3.0" upper="3.0" effort="1" velocity="1"/>
  </joint>
  <joint name="wrist_yaw" type="revolute">
    <parent link="wrist_1"/> <child link="wrist_2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/> <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="1" velocity="1"/>
  </joint>
  <joint name="wrist_roll" type="revolute">
    <parent link="wrist_2"/> <child link="wrist_3"/>
    <origin xyz="0 0 0" rpy="0 0 0"/> <axis xyz="1 0 0"/>
    <limit lower="-3.0" upper="3.0" effort="1" velocity="1"/>
  </joint>
  <joint name="tool_mount" type="fixed">
    <parent link="wrist_3"/> <child link="tool"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
  </joint>
</robot>
