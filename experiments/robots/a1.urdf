<?xml version="1.0"?>
<!-- The kinematics of pybullet_data/a1/a1.urdf (pybullet 3.2.7, SHA-256 6250449e1f1703a04a863d948fa15d19706b12029272c7a86cedfdb1ee8ca8d8),
     extracted by experiments/robots/extract.py: links, and joints' type, parent,
     child, origin, axis and limits only. Licence of the source: none stated in the file or beside it; distributed in the pybullet wheel, whose package licence is zlib. -->
<robot name="a1_description">
  <link name="trunk" />
  <link name="imu_link" />
  <link name="FR_hip" />
  <link name="FR_upper_shoulder" />
  <link name="FR_upper" />
  <link name="FR_lower" />
  <link name="FR_toe" />
  <link name="FL_hip" />
  <link name="FL_upper_shoulder" />
  <link name="FL_upper" />
  <link name="FL_lower" />
  <link name="FL_toe" />
  <link name="RR_hip" />
  <link name="RR_upper_shoulder" />
  <link name="RR_upper" />
  <link name="RR_lower" />
  <link name="RR_toe" />
  <link name="RL_hip" />
  <link name="RL_upper_shoulder" />
  <link name="RL_upper" />
  <link name="RL_lower" />
  <link name="RL_toe" />
  <joint name="imu_joint" type="fixed">
    <parent link="trunk" />
    <child link="imu_link" />
    <origin rpy="0 0 0" xyz="0 0 0" />
  </joint>
  <joint name="FR_hip_joint" type="revolute">
    <parent link="trunk" />
    <child link="FR_hip" />
    <origin rpy="0 0 0" xyz="0.183 -0.047 0" />
    <axis xyz="1 0 0" />
    <limit effort="20" lower="-0.802851455917" upper="0.802851455917" velocity="52.4" />
  </joint>
  <joint name="FR_hip_fixed" type="fixed">
    <parent link="FR_hip" />
    <child link="FR_upper_shoulder" />
    <origin rpy="0 0 0" xyz="0 -0.081 0" />
  </joint>
  <joint name="FR_upper_joint" type="revolute">
    <parent link="FR_hip" />
    <child link="FR_upper" />
    <origin rpy="0 0 0" xyz="0 -0.08505 0" />
    <axis xyz="0 1 0" />
    <limit effort="55" lower="-1.0471975512" upper="4.18879020479" velocity="28.6" />
  </joint>
  <joint name="FR_lower_joint" type="revolute">
    <parent link="FR_upper" />
    <child link="FR_lower" />
    <origin rpy="0 0 0" xyz="0 0 -0.2" />
    <axis xyz="0 1 0" />
    <limit effort="55" lower="-2.69653369433" upper="-0.916297857297" velocity="28.6" />
  </joint>
  <joint name="FR_toe_fixed" type="fixed">
    <parent link="FR_lower" />
    <child link="FR_toe" />
    <origin rpy="0 0 0" xyz="0 0 -0.2" />
  </joint>
  <joint name="FL_hip_joint" type="revolute">
    <parent link="trunk" />
    <child link="FL_hip" />
    <origin rpy="0 0 0" xyz="0.183 0.047 0" />
    <axis xyz="1 0 0" />
    <limit effort="20" lower="-0.802851455917" upper="0.802851455917" velocity="52.4" />
  </joint>
  <joint name="FL_hip_fixed" type="fixed">
    <parent link="FL_hip" />
    <child link="FL_upper_shoulder" />
    <origin rpy="0 0 0" xyz="0 0.081 0" />
  </joint>
  <joint name="FL_upper_joint" type="revolute">
    <parent link="FL_hip" />
    <child link="FL_upper" />
    <origin rpy="0 0 0" xyz="0 0.08505 0" />
    <axis xyz="0 1 0" />
    <limit effort="55" lower="-1.0471975512" upper="4.18879020479" velocity="28.6" />
  </joint>
  <joint name="FL_lower_joint" type="revolute">
    <parent link="FL_upper" />
    <child link="FL_lower" />
    <origin rpy="0 0 0" xyz="0 0 -0.2" />
    <axis xyz="0 1 0" />
    <limit effort="55" lower="-2.69653369433" upper="-0.916297857297" velocity="28.6" />
  </joint>
  <joint name="FL_toe_fixed" type="fixed">
    <parent link="FL_lower" />
    <child link="FL_toe" />
    <origin rpy="0 0 0" xyz="0 0 -0.2" />
  </joint>
  <joint name="RR_hip_joint" type="revolute">
    <parent link="trunk" />
    <child link="RR_hip" />
    <origin rpy="0 0 0" xyz="-0.183 -0.047 0" />
    <axis xyz="1 0 0" />
    <limit effort="20" lower="-0.802851455917" upper="0.802851455917" velocity="52.4" />
  </joint>
  <joint name="RR_hip_fixed" type="fixed">
    <parent link="RR_hip" />
    <child link="RR_upper_shoulder" />
    <origin rpy="0 0 0" xyz="0 -0.081 0" />
  </joint>
  <joint name="RR_upper_joint" type="revolute">
    <parent link="RR_hip" />
    <child link="RR_upper" />
    <origin rpy="0 0 0" xyz="0 -0.08505 0" />
    <axis xyz="0 1 0" />
    <limit effort="55" lower="-1.0471975512" upper="4.18879020479" velocity="28.6" />
  </joint>
  <joint name="RR_lower_joint" type="revolute">
    <parent link="RR_upper" />
    <child link="RR_lower" />
    <origin rpy="0 0 0" xyz="0 0 -0.2" />
    <axis xyz="0 1 0" />
    <limit effort="55" lower="-2.69653369433" upper="-0.916297857297" velocity="28.6" />
  </joint>
  <joint name="RR_toe_fixed" type="fixed">
    <parent link="RR_lower" />
    <child link="RR_toe" />
    <origin rpy="0 0 0" xyz="0 0 -0.2" />
  </joint>
  <joint name="RL_hip_joint" type="revolute">
    <parent link="trunk" />
    <child link="RL_hip" />
    <origin rpy="0 0 0" xyz="-0.183 0.047 0" />
    <axis xyz="1 0 0" />
    <limit effort="20" lower="-0.802851455917" upper="0.802851455917" velocity="52.4" />
  </joint>
  <joint name="RL_hip_fixed" type="fixed">
    <parent link="RL_hip" />
    <child link="RL_upper_shoulder" />
    <origin rpy="0 0 0" xyz="0 0.081 0" />
  </joint>
  <joint name="RL_upper_joint" type="revolute">
    <parent link="RL_hip" />
    <child link="RL_upper" />
    <origin rpy="0 0 0" xyz="0 0.08505 0" />
    <axis xyz="0 1 0" />
    <limit effort="55" lower="-1.0471975512" upper="4.18879020479" velocity="28.6" />
  </joint>
  <joint name="RL_lower_joint" type="revolute">
    <parent link="RL_upper" />
    <child link="RL_lower" />
    <origin rpy="0 0 0" xyz="0 0 -0.2" />
    <axis xyz="0 1 0" />
    <limit effort="55" lower="-2.69653369433" upper="-0.916297857297" velocity="28.6" />
  </joint>
  <joint name="RL_toe_fixed" type="fixed">
    <parent link="RL_lower" />
    <child link="RL_toe" />
    <origin rpy="0 0 0" xyz="0 0 -0.2" />
  </joint>
</robot>
