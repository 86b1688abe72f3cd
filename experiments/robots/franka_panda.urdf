<?xml version="1.0"?>
<!-- The kinematics of pybullet_data/franka_panda/panda.urdf (pybullet 3.2.7, SHA-256 9c27cf846302e26a1d3a44ccfd4dd2dbba89cccc9f17b96b6bd1f8bceedd1ff0),
     extracted by experiments/robots/extract.py: links, and joints' type, parent,
     child, origin, axis and limits only. Licence of the source: Apache-2.0 (franka_panda/LICENSE.txt of pybullet_data). -->
<robot name="panda">
  <link name="panda_link0" />
  <link name="panda_link1" />
  <link name="panda_link2" />
  <link name="panda_link3" />
  <link name="panda_link4" />
  <link name="panda_link5" />
  <link name="panda_link6" />
  <link name="panda_link7" />
  <link name="panda_link8" />
  <link name="panda_hand" />
  <link name="panda_leftfinger" />
  <link name="panda_rightfinger" />
  <link name="panda_grasptarget" />
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0" />
    <child link="panda_link1" />
    <origin rpy="0 0 0" xyz="0 0 0.333" />
    <axis xyz="0 0 1" />
    <limit effort="87" lower="-2.9671" upper="2.9671" velocity="2.1750" />
  </joint>
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1" />
    <child link="panda_link2" />
    <origin rpy="-1.57079632679 0 0" xyz="0 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="87" lower="-1.8326" upper="1.8326" velocity="2.1750" />
  </joint>
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2" />
    <child link="panda_link3" />
    <origin rpy="1.57079632679 0 0" xyz="0 -0.316 0" />
    <axis xyz="0 0 1" />
    <limit effort="87" lower="-2.9671" upper="2.9671" velocity="2.1750" />
  </joint>
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3" />
    <child link="panda_link4" />
    <origin rpy="1.57079632679 0 0" xyz="0.0825 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="87" lower="-3.1416" upper="0.0" velocity="2.1750" />
  </joint>
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4" />
    <child link="panda_link5" />
    <origin rpy="-1.57079632679 0 0" xyz="-0.0825 0.384 0" />
    <axis xyz="0 0 1" />
    <limit effort="12" lower="-2.9671" upper="2.9671" velocity="2.6100" />
  </joint>
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5" />
    <child link="panda_link6" />
    <origin rpy="1.57079632679 0 0" xyz="0 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="12" lower="-0.0873" upper="3.8223" velocity="2.6100" />
  </joint>
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6" />
    <child link="panda_link7" />
    <origin rpy="1.57079632679 0 0" xyz="0.088 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="12" lower="-2.9671" upper="2.9671" velocity="2.6100" />
  </joint>
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7" />
    <child link="panda_link8" />
    <origin rpy="0 0 0" xyz="0 0 0.107" />
    <axis xyz="0 0 0" />
  </joint>
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8" />
    <child link="panda_hand" />
    <origin rpy="0 0 -0.785398163397" xyz="0 0 0" />
  </joint>
  <joint name="panda_finger_joint1" type="prismatic">
    <parent link="panda_hand" />
    <child link="panda_leftfinger" />
    <origin rpy="0 0 0" xyz="0 0 0.0584" />
    <axis xyz="0 1 0" />
    <limit effort="20" lower="0.0" upper="0.04" velocity="0.2" />
  </joint>
  <joint name="panda_finger_joint2" type="prismatic">
    <parent link="panda_hand" />
    <child link="panda_rightfinger" />
    <origin rpy="0 0 0" xyz="0 0 0.0584" />
    <axis xyz="0 -1 0" />
    <limit effort="20" lower="0.0" upper="0.04" velocity="0.2" />
  </joint>
  <joint name="panda_grasptarget_hand" type="fixed">
    <parent link="panda_hand" />
    <child link="panda_grasptarget" />
    <origin rpy="0 0 0" xyz="0 0 0.105" />
  </joint>
</robot>
