<?xml version="1.0"?>
<!-- A spatial three-joint arm for tests/test_arms.py: a fixed mount, revolute, continuous and prismatic
     joints with tilted origins and a skew axis, inertial frames rotated, and two links fixed to
     moving ones (a tool, a camera), to be merged. -->
<robot name="spatial3">
  <link name="world"/>
  <link name="base"><inertial><mass value="5"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="mount" type="fixed"><parent link="world"/><child link="base"/><origin xyz="0 0 0.2" rpy="0 0 0.3"/></joint>
  <link name="upper">
    <inertial><origin xyz="0.05 0.01 0.25" rpy="0.2 -0.1 0.4"/><mass value="3.2"/>
      <inertia ixx="0.12" ixy="0.01" ixz="-0.02" iyy="0.15" iyz="0.005" izz="0.04"/></inertial>
  </link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/><axis xyz="0 0 1"/><limit effort="100" velocity="3" lower="-3" upper="3"/></joint>
  <link name="fore">
    <inertial><origin xyz="0.2 0 0.02" rpy="0 0.3 0"/><mass value="2.1"/>
      <inertia ixx="0.03" ixy="0" ixz="0.004" iyy="0.08" iyz="0" izz="0.07"/></inertial>
  </link>
  <joint name="elbow" type="continuous"><parent link="upper"/><child link="fore"/>
    <origin xyz="0.02 0 0.5" rpy="1.5707963267948966 0 0.1"/><axis xyz="0 0.6 0.8"/></joint>
  <link name="slide">
    <inertial><origin xyz="0 0.01 0.05" rpy="0 0 0"/><mass value="0.8"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="extend" type="prismatic"><parent link="fore"/><child link="slide"/>
    <origin xyz="0.4 0 0" rpy="0 1.5707963267948966 0"/><axis xyz="0 0 1"/><limit effort="50" velocity="1" lower="0" upper="0.3"/></joint>
  <link name="tool"><inertial><origin xyz="0 0 0.03" rpy="0 0 0"/><mass value="0.4"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.0005"/></inertial></link>
  <joint name="flange" type="fixed"><parent link="slide"/><child link="tool"/><origin xyz="0 0 0.1" rpy="0.2 0 0"/></joint>
  <link name="camera"><inertial><mass value="0.2"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial></link>
  <joint name="cam_mount" type="fixed"><parent link="fore"/><child link="camera"/><origin xyz="0.1 0.05 0" rpy="0 0 0"/></joint>
</robot>
