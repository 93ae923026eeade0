<?xml version="1.0"?>
<!-- A three-joint elbow arm (waist, shoulder, elbow: the first three joints of a PUMA-like arm) as
     a URDF file, for examples/elbow3_urdf.py: links as uniform rods and blocks (their inertia
     tensors about their centres of mass), a tool fixed to the forearm (merged into it on reading). -->
<robot name="elbow3">
  <link name="world"/>
  <link name="pedestal">
    <inertial><mass value="20"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
  </link>
  <joint name="bolted" type="fixed"><parent link="world"/><child link="pedestal"/><origin xyz="0 0 0.5"/></joint>
  <link name="turret">
    <inertial><origin xyz="0 0 0.05"/><mass value="6"/>
      <inertia ixx="0.04" ixy="0" ixz="0" iyy="0.04" iyz="0" izz="0.06"/></inertial>
  </link>
  <joint name="waist" type="continuous"><parent link="pedestal"/><child link="turret"/><axis xyz="0 0 1"/></joint>
  <link name="upper_arm">
    <inertial><origin xyz="0.2 0 0"/><mass value="8"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.11" iyz="0" izz="0.11"/></inertial>
  </link>
  <joint name="shoulder" type="revolute"><parent link="turret"/><child link="upper_arm"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/><limit effort="200" velocity="3" lower="-2.5" upper="2.5"/></joint>
  <link name="forearm">
    <inertial><origin xyz="0.18 0 0"/><mass value="4"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.045" iyz="0" izz="0.045"/></inertial>
  </link>
  <joint name="elbow" type="revolute"><parent link="upper_arm"/><child link="forearm"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 1 0"/><limit effort="100" velocity="3" lower="-2.8" upper="2.8"/></joint>
  <link name="tool">
    <inertial><mass value="1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="flange" type="fixed"><parent link="forearm"/><child link="tool"/><origin xyz="0.36 0 0"/></joint>
</robot>
