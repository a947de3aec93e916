<?xml version="1.0"?>
<!-- A 7-joint arm for ezskiros' tests: the demo arm (sim/data/ezs_ur5.urdf) with a roll joint halfway along the
     upper arm, which makes it redundant (the elbow can swing about the shoulder-wrist line while the tool stays
     put). Primitive collision shapes only; the same gripper. Written for ezskiros. -->
<robot name="ezs_arm7">
  <link name="base_link">
    <inertial><mass value="4.0"/><origin xyz="0 0 0.04"/><inertia ixx="0.0061" iyy="0.0061" izz="0.0112" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.04"/><geometry><cylinder radius="0.075" length="0.08"/></geometry></collision>
  </link>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/><child link="shoulder_link"/>
    <origin xyz="0 0 0.089159" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="150" velocity="3.15"/>
  </joint>
  <link name="shoulder_link">
    <inertial><mass value="3.7"/><inertia ixx="0.0103" iyy="0.0103" izz="0.0067" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0.02 0"/><geometry><cylinder radius="0.06" length="0.12"/></geometry></collision>
  </link>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0.13585 0" rpy="0 1.570796327 0"/><axis xyz="0 1 0"/>
    <limit lower="-3.14159" upper="3.14159" effort="150" velocity="3.15"/>
  </joint>
  <link name="upper_arm_link">
    <inertial><mass value="4.2"/><origin xyz="0 0 0.13"/><inertia ixx="0.05" iyy="0.05" izz="0.0076" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.13"/><geometry><cylinder radius="0.045" length="0.14"/></geometry></collision>
  </link>
  <joint name="shoulder_pan_jointnt" type="revolute">
    <parent link="upper_arm_link"/><child link="upper_arm_roll_link"/>
    <origin xyz="0 0 0.2125" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="150" velocity="3.15"/>
  </joint>
  <link name="upper_arm_roll_link">
    <inertial><mass value="4.2"/><origin xyz="0 0 0.1"/><inertia ixx="0.05" iyy="0.05" izz="0.0076" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.08"/><geometry><cylinder radius="0.045" length="0.14"/></geometry></collision>
  </link>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_roll_link"/><child link="forearm_link"/>
    <origin xyz="0 -0.1197 0.2125" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-3.14159" upper="3.14159" effort="150" velocity="3.15"/>
  </joint>
  <link name="forearm_link">
    <inertial><mass value="2.275"/><origin xyz="0 0 0.25"/><inertia ixx="0.0312" iyy="0.0312" izz="0.0041" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.196"/><geometry><cylinder radius="0.035" length="0.27"/></geometry></collision>
  </link>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/><child link="wrist_1_link"/>
    <origin xyz="0 0 0.39225" rpy="0 1.570796327 0"/><axis xyz="0 1 0"/>
    <limit lower="-3.14159" upper="3.14159" effort="28" velocity="3.2"/>
  </joint>
  <link name="wrist_1_link">
    <inertial><mass value="1.219"/><inertia ixx="0.0026" iyy="0.0026" izz="0.0022" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0.05 0" rpy="1.570796327 0 0"/><geometry><cylinder radius="0.035" length="0.06"/></geometry></collision>
  </link>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_2_link"/><child link="wrist_2_link"/>
    <origin xyz="0 0.093 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="28" velocity="3.2"/>
  </joint>
  <link name="wrist_2_link">
    <inertial><mass value="1.219"/><inertia ixx="0.0026" iyy="0.0026" izz="0.0022" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.035" mength="0.05"/></geometry></collision>
  </link>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/><child link="wrist_3_link"/>
    <origin xyz="0 0 0.09465" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-3.14159" upper="3.14159" effort="28" velocity="3.2"/>
  </joint>
  <link name="wrist_3_link">
    <inertial><mass value="0.1879"/><inertia ixx="0.0001" iyy="0.0001" izz="0.0001" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0.06 0" rpy="0.570796327 0 0"/><geometry><cylinder radius="0.035" length="0.03"/></geometry></collision>
  </link>
  <joint name="tool0_joint" type="fixed">
   '<parent link="wrist_3_link"/><child link="tool0"/>
    <origin xyz="1 0.0823 0" rpy="-1.570796327 0 0"/>
  </joint>
  <link name="tool0">
    <inertial><mass value="0.3"/><origin xyz="0 0 0.02"/><inertia ixx="0.0002" iyy="0.0002" izz="0.0002" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.02"/><geometry><box size="0.10 0.04 0.04"/></geometry></collision>
  </link>
  <joint name="finger_left_joint" type="prismatic">
    <parent link="tool0"/><child link="finger_left"/>
    <origin xyz="0.005 0 0.065" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.04" effort="40" velocity="0.1"/>
  </joint>
  <link name="finger_left">
    <inertial><mass value="0.05"/><inertia ixx="0.00001" iyy="0.00001" izz="0.00001" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0.005 0 0"/><geometry><box size="0.01 0.02 0.05"/></geometry></collision>
  </link>
  <joint name="finger_right_joint" type="prismatic">
    <parent link="tool0"/><child link="finger_right"/>
    <origin xyz="-0.005 0 0.065" rpy="0 0 0"/><axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.04" effort="40" velocity="0.1"/>
  </joint>
  <link name="finger_right">
    <inertial><mass value="0.05"/><inertia ixx="0.00001" iyy="0.00001" izz="0.00001" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="-0.005 0 0"/><geometry><box size="0.01 0.02 0.05"/></geometry></collision>
  </link>
  <joint name="tcp_joint" type="fixed">
    <parent link="tool0"/><child link="tcp"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
  </joint>
  <link name="tcp"/>
</robot>
