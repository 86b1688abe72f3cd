<?xml version="1.0"?>
<!-- The Robonova-I's legs as the thesis models them (the 2013 thesis, eqs. [13], [14], [18]),
     converted from cm to metres; written for screwkin, checked against its built-in model
     (tests/urdf.rs). The thesis's frame, not ROS's: x lateral (towards the right leg),
     y forward, z up, from the waist centre. Each joint's frame sits on its axis at the point
     the thesis gives (r_i); the foot frame is the ankle-roll point (2.5, 0, -19) cm. The left
     leg is the mirror image of the right in the plane x = 0: points mirrored, the roll axes
     (pseudovectors) reversed, so that equal joint values give mirror-image poses. Limits are
     the thesis's motor ranges in radians. -->
<robot name="robonova_legs">
  <link name="waist"/>
  <link name="right_hip_roll_link"/>
  <joint name="right_hip_roll" type="revolute">
    <parent link="waist"/>
    <child link="right_hip_roll_link"/>
    <origin xyz="0.025 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5707963267948966" upper="0.3490658503988659" effort="1" velocity="1"/>
  </joint>
  <link name="right_thigh"/>
  <joint name="right_hip_pitch" type="revolute">
    <parent link="right_hip_roll_link"/>
    <child link="right_thigh"/>
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="1" velocity="1"/>
  </joint>
  <link name="right_shin"/>
  <joint name="right_knee" type="revolute">
    <parent link="right_thigh"/>
    <child link="right_shin"/>
    <origin xyz="0 0.029 -0.06" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.7453292519943295" upper="0.5235987755982988" effort="1" velocity="1"/>
  </joint>
  <link name="right_ankle"/>
  <joint name="right_ankle_pitch" type="revolute">
    <parent link="right_shin"/>
    <child link="right_ankle"/>
    <origin xyz="0 -0.029 -0.05" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.0471975511965976" upper="1.9198621771937625" effort="1" velocity="1"/>
  </joint>
  <link name="right_foot"/>
  <joint name="right_ankle_roll" type="revolute">
    <parent link="right_ankle"/>
    <child link="right_foot"/>
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2617993877991494" upper="0.7853981633974483" effort="1" velocity="1"/>
  </joint>
  <link name="left_hip_roll_link"/>
  <joint name="left_hip_roll" type="revolute">
    <parent link="waist"/>
    <child link="left_hip_roll_link"/>
    <origin xyz="-0.025 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5707963267948966" upper="0.3490658503988659" effort="1" velocity="1"/>
  </joint>
  <link name="left_thigh"/>
  <joint name="left_hip_pitch" type="revolute">
    <parent link="left_hip_roll_link"/>
    <child link="left_thigh"/>
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="1" velocity="1"/>
  </joint>
  <link name="left_shin"/>
  <joint name="left_knee" type="revolute">
    <parent link="left_thigh"/>
    <child link="left_shin"/>
    <origin xyz="0 0.029 -0.06" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.7453292519943295" upper="0.5235987755982988" effort="1" velocity="1"/>
  </joint>
  <link name="left_ankle"/>
  <joint name="left_ankle_pitch" type="revolute">
    <parent link="left_shin"/>
    <child link="left_ankle"/>
    <origin xyz="0 -0.029 -0.05" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.0471975511965976" upper="1.9198621771937625" effort="1" velocity="1"/>
  </joint>
  <link name="left_foot"/>
  <joint name="left_ankle_roll" type="revolute">
    <parent link="left_ankle"/>
    <child link="left_foot"/>
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.2617993877991494" upper="0.7853981633974483" effort="1" velocity="1"/>
  </joint>
</robot>
