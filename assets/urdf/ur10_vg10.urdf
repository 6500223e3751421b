<?xml version="1.0"?>
<robot name="ur10_vg10">
  <link name="base_link">
    <inertial><mass value="4"/><origin xyz="0 0 0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.045" rpy="0 0 0"/><geometry><capsule radius="0.08" length="0.001"/></geometry><material name="base_link_capsule"><color rgba="0.15 0.15 0.15 1"/></material></visual>
    <collision><origin xyz="0 0 0.045" rpy="0 0 0"/><geometry><capsule radius="0.08" length="0.001"/></geometry></collision>
  </link>
  <link name="shoulder_link">
    <inertial><mass value="7.778"/><origin xyz="0 0 0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.092" rpy="0 0 0"/><geometry><capsule radius="0.075" length="0.001"/></geometry><material name="shoulder_link_capsule"><color rgba="0.2 0.45 0.8 1"/></material></visual>
    <collision><origin xyz="0 0 0.092" rpy="0 0 0"/><geometry><capsule radius="0.075" length="0.001"/></geometry></collision>
  </link>
  <link name="upper_arm_link">
    <inertial><mass value="12.93"/><origin xyz="0 0 0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.13" rpy="0 0 0"/><geometry><capsule radius="0.075" length="0.04"/></geometry><material name="upper_arm_link_capsule"><color rgba="0.2 0.45 0.8 1"/></material></visual>
    <collision><origin xyz="0 0 0.13" rpy="0 0 0"/><geometry><capsule radius="0.075" length="0.04"/></geometry></collision>
    <visual><origin xyz="-0.306 0 0.176" rpy="0 1.57079633 0"/><geometry><capsule radius="0.058" length="0.354"/></geometry><material name="upper_arm_link_capsule"><color rgba="0.75 0.78 0.82 1"/></material></visual>
    <collision><origin xyz="-0.306 0 0.176" rpy="0 1.57079633 0"/><geometry><capsule radius="0.058" length="0.354"/></geometry></collision>
    <visual><origin xyz="-0.612 0 0.125" rpy="0 0 0"/><geometry><capsule radius="0.06" length="0.04"/></geometry><material name="upper_arm_link_capsule"><color rgba="0.2 0.45 0.8 1"/></material></visual>
    <collision><origin xyz="-0.612 0 0.125" rpy="0 0 0"/><geometry><capsule radius="0.06" length="0.04"/></geometry></collision>
  </link>
  <link name="forearm_link">
    <inertial><mass value="3.87"/><origin xyz="0 0 0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="-0.29 0 0.05" rpy="0 1.57079633 0"/><geometry><capsule radius="0.046" length="0.368"/></geometry><material name="forearm_link_capsule"><color rgba="0.75 0.78 0.82 1"/></material></visual>
    <collision><origin xyz="-0.29 0 0.05" rpy="0 1.57079633 0"/><geometry><capsule radius="0.046" length="0.368"/></geometry></collision>
    <visual><origin xyz="-0.5723 0 0.08" rpy="0 0 0"/><geometry><capsule radius="0.045" length="0.03"/></geometry><material name="forearm_link_capsule"><color rgba="0.2 0.45 0.8 1"/></material></visual>
    <collision><origin xyz="-0.5723 0 0.08" rpy="0 0 0"/><geometry><capsule radius="0.045" length="0.03"/></geometry></collision>
  </link>
  <link name="wrist_1_link">
    <inertial><mass value="1.96"/><origin xyz="0 0 0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.17" rpy="0 0 0"/><geometry><capsule radius="0.045" length="0.01"/></geometry><material name="wrist_1_link_capsule"><color rgba="0.2 0.45 0.8 1"/></material></visual>
    <collision><origin xyz="0 0 0.17" rpy="0 0 0"/><geometry><capsule radius="0.045" length="0.01"/></geometry></collision>
  </link>
  <link name="wrist_2_link">
    <inertial><mass value="1.96"/><origin xyz="0 0 0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.085" rpy="0 0 0"/><geometry><capsule radius="0.045" length="0.01"/></geometry><material name="wrist_2_link_capsule"><color rgba="0.2 0.45 0.8 1"/></material></visual>
    <collision><origin xyz="0 0 0.085" rpy="0 0 0"/><geometry><capsule radius="0.045" length="0.01"/></geometry></collision>
  </link>
  <link name="wrist_3_link">
    <inertial><mass value="0.202"/><origin xyz="0 0 0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.07" rpy="0 0 0"/><geometry><capsule radius="0.045" length="0.001"/></geometry><material name="wrist_3_link_capsule"><color rgba="0.15 0.15 0.15 1"/></material></visual>
    <collision><origin xyz="0 0 0.07" rpy="0 0 0"/><geometry><capsule radius="0.045" length="0.001"/></geometry></collision>
  </link>
  <joint name="shoulder_pan_joint" type="revolute"><parent link="base_link"/><child link="shoulder_link"/><origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-6.28318531" upper="6.28318531" effort="330" velocity="2.094"/></joint>
  <joint name="shoulder_lift_joint" type="revolute"><parent link="shoulder_link"/><child link="upper_arm_link"/><origin xyz="0 0 0.1273" rpy="1.57079633 0 0"/><axis xyz="0 0 1"/><limit lower="-6.28318531" upper="6.28318531" effort="330" velocity="2.094"/></joint>
  <joint name="elbow_joint" type="revolute"><parent link="upper_arm_link"/><child link="forearm_link"/><origin xyz="-0.612 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-6.28318531" upper="6.28318531" effort="150" velocity="3.14159"/></joint>
  <joint name="wrist_1_joint" type="revolute"><parent link="forearm_link"/><child link="wrist_1_link"/><origin xyz="-0.5723 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-6.28318531" upper="6.28318531" effort="56" velocity="3.14159"/></joint>
  <joint name="wrist_2_joint" type="revolute"><parent link="wrist_1_link"/><child link="wrist_2_link"/><origin xyz="0 0 0.163941" rpy="1.57079633 0 0"/><axis xyz="0 0 1"/><limit lower="-6.28318531" upper="6.28318531" effort="56" velocity="3.14159"/></joint>
  <joint name="wrist_3_joint" type="revolute"><parent link="wrist_2_link"/><child link="wrist_3_link"/><origin xyz="0 0 0.1157" rpy="-1.57079633 0 0"/><axis xyz="0 0 1"/><limit lower="-6.28318531" upper="6.28318531" effort="56" velocity="3.14159"/></joint>
  <link name="flange">
    <inertial><mass value="0"/><origin xyz="0 0 0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="flange_joint" type="fixed"><parent link="wrist_3_link"/><child link="flange"/><origin xyz="0 0 0.0922" rpy="0 0 0"/></joint>
  <link name="tool_body">
    <inertial><mass value="0.3"/><origin xyz="0 0 0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.06"/></geometry><material name="tool_body_cylinder"><color rgba="0.15 0.15 0.15 1"/></material></visual>
    <collision><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.06"/></geometry></collision>
    <visual><origin xyz="0 0 0.075" rpy="0 0 0"/><geometry><cylinder radius="0.022" length="0.03"/></geometry><material name="tool_body_cylinder"><color rgba="0.9 0.5 0.1 1"/></material></visual>
    <collision><origin xyz="0 0 0.075" rpy="0 0 0"/><geometry><cylinder radius="0.022" length="0.03"/></geometry></collision>
  </link>
  <joint name="tool_body_joint" type="fixed"><parent link="flange"/><child link="tool_body"/><origin xyz="0 0 0" rpy="0 0 0"/></joint>
  <link name="tool_link">
    <inertial><mass value="0"/><origin xyz="0 0 0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="tool_joint" type="fixed"><parent link="flange"/><child link="tool_link"/><origin xyz="0 0 0.09" rpy="0 0 0"/></joint>
  <link name="camera_link">
    <inertial><mass value="0.2"/><origin xyz="0 0 0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.05 0.1 0.035"/></geometry><material name="camera_link_box"><color rgba="0.1 0.1 0.1 1"/></material></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.05 0.1 0.035"/></geometry></collision>
  </link>
  <joint name="camera_joint" type="fixed"><parent link="flange"/><child link="camera_link"/><origin xyz="0.085 0 0.035" rpy="0 0.261799388 0"/></joint>
</robot>
