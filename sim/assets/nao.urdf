<?xml version="1.0"?>
<!-- A small humanoid in the spirit of the Nao, made of boxes: minidiarc/sim/humanoid.py drives it.
     Standing, the soles are 0.245 m below the pelvis origin. Joint axes are chosen so that a positive
     shoulder angle raises an arm forward, a positive neck angle tilts the head up (the dark visor is its
     face) and a positive knee angle bends the knee. -->
<robot name="nao_like">
  <link name="pelvis">
    <inertial><origin xyz="0 0 0"/><mass value="1.0"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial>
    <visual><origin xyz="0 0 0"/><geometry><box size="0.07 0.1 0.05"/></geometry><material name="mat1"><color rgba="0.35 0.38 0.45 1"/></material></visual>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.07 0.1 0.05"/></geometry></collision>
  </link>
  <link name="torso">
    <inertial><origin xyz="0 0 0.07"/><mass value="1.0"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial>
    <visual><origin xyz="0 0 0.07"/><geometry><box size="0.07 0.11 0.14"/></geometry><material name="mat2"><color rgba="0.92 0.92 0.95 1"/></material></visual>
    <collision><origin xyz="0 0 0.07"/><geometry><box size="0.07 0.11 0.14"/></geometry></collision>
  </link>
  <joint name="waist" type="fixed">
    <parent link="pelvis"/><child link="torso"/>
    <origin xyz="0 0 0.025"/><axis xyz="0 1 0"/>
  </joint>
  <link name="head">
    <inertial><origin xyz="0 0 0.05"/><mass value="0.4"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
    <visual><origin xyz="0 0 0.05"/><geometry><sphere radius="0.05"/></geometry><material name="mat3"><color rgba="0.92 0.92 0.95 1"/></material></visual>
    <visual><origin xyz="0.042 0 0.06"/><geometry><box size="0.02 0.07 0.02"/></geometry><material name="mat12"><color rgba="0.2 0.2 0.25 1"/></material></visual>
    <collision><origin xyz="0 0 0.05"/><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <joint name="neck" type="revolute">
    <parent link="torso"/><child link="head"/>
    <origin xyz="0 0 0.145"/><axis xyz="0 -1 0"/>
    <limit lower="-0.8" upper="0.8" effort="10" velocity="4"/>
  </joint>
  <link name="left_arm">
    <inertial><origin xyz="0 0 -0.08"/><mass value="0.15"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
    <visual><origin xyz="0 0 -0.08"/><geometry><box size="0.03 0.03 0.16"/></geometry><material name="mat4"><color rgba="0.25 0.45 0.85 1"/></material></visual>
    <collision><origin xyz="0 0 -0.08"/><geometry><box size="0.03 0.03 0.16"/></geometry></collision>
  </link>
  <joint name="left_shoulder" type="revolute">
    <parent link="torso"/><child link="left_arm"/>
    <origin xyz="0 0.075 0.125"/><axis xyz="0 -1 0"/>
    <limit lower="-0.5" upper="3.0" effort="30" velocity="4"/>
  </joint>
  <link name="right_arm">
    <inertial><origin xyz="0 0 -0.08"/><mass value="0.15"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
    <visual><origin xyz="0 0 -0.08"/><geometry><box size="0.03 0.03 0.16"/></geometry><material name="mat5"><color rgba="0.25 0.45 0.85 1"/></material></visual>
    <collision><origin xyz="0 0 -0.08"/><geometry><box size="0.03 0.03 0.16"/></geometry></collision>
  </link>
  <joint name="right_shoulder" type="revolute">
    <parent link="torso"/><child link="right_arm"/>
    <origin xyz="0 -0.075 0.125"/><axis xyz="0 -1 0"/>
    <limit lower="-0.5" upper="3.0" effort="30" velocity="4"/>
  </joint>
  <link name="left_thigh">
    <inertial><origin xyz="0 0 -0.05"/><mass value="0.3"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
    <visual><origin xyz="0 0 -0.05"/><geometry><box size="0.04 0.04 0.1"/></geometry><material name="mat6"><color rgba="0.92 0.92 0.95 1"/></material></visual>
    <collision><origin xyz="0 0 -0.05"/><geometry><box size="0.04 0.04 0.1"/></geometry></collision>
  </link>
  <joint name="left_hip" type="revolute">
    <parent link="pelvis"/><child link="left_thigh"/>
    <origin xyz="0 0.03 -0.025"/><axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="0.6" effort="30" velocity="4"/>
  </joint>
  <link name="left_shin">
    <inertial><origin xyz="0 0 -0.05"/><mass value="0.3"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
    <visual><origin xyz="0 0 -0.05"/><geometry><box size="0.04 0.04 0.1"/></geometry><material name="mat7"><color rgba="0.92 0.92 0.95 1"/></material></visual>
    <collision><origin xyz="0 0 -0.05"/><geometry><box size="0.04 0.04 0.1"/></geometry></collision>
  </link>
  <joint name="left_knee" type="revolute">
    <parent link="left_thigh"/><child link="left_shin"/>
    <origin xyz="0 0 -0.10"/><axis xyz="0 1 0"/>
    <limit lower="0.0" upper="2.3" effort="30" velocity="4"/>
  </joint>
  <link name="left_foot">
    <inertial><origin xyz="0.015 0 -0.01"/><mass value="0.2"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
    <visual><origin xyz="0.015 0 -0.01"/><geometry><box size="0.1 0.05 0.02"/></geometry><material name="mat8"><color rgba="0.35 0.38 0.45 1"/></material></visual>
    <collision><origin xyz="0.015 0 -0.01"/><geometry><box size="0.1 0.05 0.02"/></geometry></collision>
  </link>
  <joint name="left_ankle" type="revolute">
    <parent link="left_shin"/><child link="left_foot"/>
    <origin xyz="0 0 -0.10"/><axis xyz="0 1 0"/>
    <limit lower="-1.3" upper="0.8" effort="30" velocity="4"/>
  </joint>
  <link name="right_thigh">
    <inertial><origin xyz="0 0 -0.05"/><mass value="0.3"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
    <visual><origin xyz="0 0 -0.05"/><geometry><box size="0.04 0.04 0.1"/></geometry><material name="mat9"><color rgba="0.92 0.92 0.95 1"/></material></visual>
    <collision><origin xyz="0 0 -0.05"/><geometry><box size="0.04 0.04 0.1"/></geometry></collision>
  </link>
  <joint name="right_hip" type="revolute">
    <parent link="pelvis"/><child link="right_thigh"/>
    <origin xyz="0 -0.03 -0.025"/><axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="0.6" effort="30" velocity="4"/>
  </joint>
  <link name="right_shin">
    <inertial><origin xyz="0 0 -0.05"/><mass value="0.3"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
    <visual><origin xyz="0 0 -0.05"/><geometry><box size="0.04 0.04 0.1"/></geometry><material name="mat10"><color rgba="0.92 0.92 0.95 1"/></material></visual>
    <collision><origin xyz="0 0 -0.05"/><geometry><box size="0.04 0.04 0.1"/></geometry></collision>
  </link>
  <joint name="right_knee" type="revolute">
    <parent link="right_thigh"/><child link="right_shin"/>
    <origin xyz="0 0 -0.10"/><axis xyz="0 1 0"/>
    <limit lower="0.0" upper="2.3" effort="30" velocity="4"/>
  </joint>
  <link name="right_foot">
    <inertial><origin xyz="0.015 0 -0.01"/><mass value="0.2"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
    <visual><origin xyz="0.015 0 -0.01"/><geometry><box size="0.1 0.05 0.02"/></geometry><material name="mat11"><color rgba="0.35 0.38 0.45 1"/></material></visual>
    <collision><origin xyz="0.015 0 -0.01"/><geometry><box size="0.1 0.05 0.02"/></geometry></collision>
  </link>
  <joint name="right_ankle" type="revolute">
    <parent link="right_shin"/><child link="right_foot"/>
    <origin xyz="0 0 -0.10"/><axis xyz="0 1 0"/>
    <limit lower="-1.3" upper="0.8" effort="30" velocity="4"/>
  </joint>
</robot>
