<?xml version="1.0"?>
<!-- A six-joint humanoid leg written for screwkin (not a real robot's dimensions): ROS's
     frame, x forward, y left, z up, metres. Hip yaw, roll and pitch axes meet at one point
     (the hip, 5 cm right of and 3 cm below the pelvis frame); the knee 20 cm below; ankle pitch
     and roll axes meet 20 cm below the knee; the sole frame 4 cm below the ankle and 2 cm
     forward, turned by a fixed joint with rpy. Paden-Kahan subproblems 2 and 3 apply: screwkin
     solves it in closed form (ik::closed_form::six_joint_leg) and by the numerical methods. -->
<robot name="humanoid_leg6">
  <link name="pelvis"/>
  <link name="hip"/>
  <link name="hip_yaw_link"/>
  <link name="hip_roll_link"/>
  <link name="thigh"/>
  <link name="shin"/>
  <link name="ankle_pitch_link"/>
  <link name="foot"/>
  <link name="sole"/>
  <joint name="pelvis_to_hip" type="fixed">
    <parent link="pelvis"/>
    <child link="hip"/>
    <origin xyz="0 -0.05 -0.03" rpy="0 0 0"/>
  </joint>
  <joint name="hip_yaw" type="revolute">
    <parent link="hip"/>
    <child link="hip_yaw_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.8" effort="10" velocity="5"/>
  </joint>
  <joint name="hip_roll" type="revolute">
    <parent link="hip_yaw_link"/>
    <child link="hip_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="10" velocity="5"/>
  </joint>
  <joint name="hip_pitch" type="revolute">
    <parent link="hip_roll_link"/>
    <child link="thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.8" upper="0.6" effort="10" velocity="5"/>
  </joint>
  <joint name="knee" type="revolute">
    <parent link="thigh"/>
    <child link="shin"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.4" effort="10" velocity="5"/>
  </joint>
  <joint name="ankle_pitch" type="revolute">
    <parent link="shin"/>
    <child link="ankle_pitch_link"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.0" effort="10" velocity="5"/>
  </joint>
  <joint name="ankle_roll" type="revolute">
    <parent link="ankle_pitch_link"/>
    <child link="foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="10" velocity="5"/>
  </joint>
  <joint name="foot_to_sole" type="fixed">
    <parent link="foot"/>
    <child link="sole"/>
    <origin xyz="0.02 0 -0.04" rpy="0 0 0.1"/>
  </joint>
</robot>
