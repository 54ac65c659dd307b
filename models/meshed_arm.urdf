<?xml version="1.0"?>
<!-- Marionette's bundled meshed robot, written by scripts/make_meshed_arm.py: the kinematics, limits and
     inertials of panda_like.urdf, its links drawn with meshes from the package meshed_arm (binary STL,
     the gripper one OBJ with its MTL colours). -->
<robot name="meshed_arm">
  <material name="white">
    <color rgba="0.94 0.94 0.93 1" />
  </material>
  <material name="dark">
    <color rgba="0.2 0.21 0.23 1" />
  </material>
  <material name="steel">
    <color rgba="0.6 0.62 0.65 1" />
  </material>
  <link name="panda_link0">
    <inertial>
      <origin xyz="-0.015 0 0.083333" rpy="0 0 0" />
      <mass value="2.92" />
      <inertia ixx="0.00292" ixy="0" ixz="0" iyy="0.00292" iyz="0" izz="0.00292" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link0_dark.stl" />
      </geometry>
      <material name="dark" />
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link0_dark.stl" />
      </geometry>
    </collision>
    <visual>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link0_white.stl" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link0_white.stl" />
      </geometry>
    </collision>
  </link>
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0" />
    <child link="panda_link1" />
    <origin xyz="0 0 0.333" rpy="0 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175" />
  </joint>
  <link name="panda_link1">
    <inertial>
      <origin xyz="0 0.024167 -0.034333" rpy="0 0 0" />
      <mass value="4.97" />
      <inertia ixx="0.00497" ixy="0" ixz="0" iyy="0.00497" iyz="0" izz="0.00497" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link1_white.stl" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link1_white.stl" />
      </geometry>
    </collision>
    <visual>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link1_dark.stl" />
      </geometry>
      <material name="dark" />
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link1_dark.stl" />
      </geometry>
    </collision>
  </link>
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1" />
    <child link="panda_link2" />
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175" />
  </joint>
  <link name="panda_link2">
    <inertial>
      <origin xyz="0 -0.17575 0" rpy="0 0 0" />
      <mass value="0.646" />
      <inertia ixx="0.000646" ixy="0" ixz="0" iyy="0.000646" iyz="0" izz="0.000646" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link2_white.stl" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link2_white.stl" />
      </geometry>
    </collision>
    <visual>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link2_dark.stl" />
      </geometry>
      <material name="dark" />
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link2_dark.stl" />
      </geometry>
    </collision>
  </link>
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2" />
    <child link="panda_link3" />
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175" />
  </joint>
  <link name="panda_link3">
    <inertial>
      <origin xyz="0.020625 0 -0.04775" rpy="0 0 0" />
      <mass value="3.228" />
      <inertia ixx="0.003228" ixy="0" ixz="0" iyy="0.003228" iyz="0" izz="0.003228" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link3_white.stl" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link3_white.stl" />
      </geometry>
    </collision>
  </link>
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3" />
    <child link="panda_link4" />
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175" />
  </joint>
  <link name="panda_link4">
    <inertial>
      <origin xyz="-0.01375 0.013667 -0.0215" rpy="0 0 0" />
      <mass value="3.587" />
      <inertia ixx="0.003587" ixy="0" ixz="0" iyy="0.003587" iyz="0" izz="0.003587" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link4_white.stl" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link4_white.stl" />
      </geometry>
    </collision>
    <visual>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link4_dark.stl" />
      </geometry>
      <material name="dark" />
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link4_dark.stl" />
      </geometry>
    </collision>
  </link>
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4" />
    <child link="panda_link5" />
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61" />
  </joint>
  <link name="panda_link5">
    <inertial>
      <origin xyz="0 0 -0.168667" rpy="0 0 0" />
      <mass value="1.226" />
      <inertia ixx="0.001226" ixy="0" ixz="0" iyy="0.001226" iyz="0" izz="0.001226" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link5_dark.stl" />
      </geometry>
      <material name="dark" />
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link5_dark.stl" />
      </geometry>
    </collision>
    <visual>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link5_white.stl" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link5_white.stl" />
      </geometry>
    </collision>
  </link>
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5" />
    <child link="panda_link6" />
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.61" />
  </joint>
  <link name="panda_link6">
    <inertial>
      <origin xyz="0.044 0.013 -0.021" rpy="0 0 0" />
      <mass value="1.666" />
      <inertia ixx="0.001666" ixy="0" ixz="0" iyy="0.001666" iyz="0" izz="0.001666" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link6_dark.stl" />
      </geometry>
      <material name="dark" />
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link6_dark.stl" />
      </geometry>
    </collision>
    <visual>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link6_white.stl" />
      </geometry>
      <material name="white" />
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link6_white.stl" />
      </geometry>
    </collision>
  </link>
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6" />
    <child link="panda_link7" />
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61" />
  </joint>
  <link name="panda_link7">
    <inertial>
      <origin xyz="0 0 0.079" rpy="0 0 0" />
      <mass value="0.735" />
      <inertia ixx="0.000735" ixy="0" ixz="0" iyy="0.000735" iyz="0" izz="0.000735" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link7_dark.stl" />
      </geometry>
      <material name="dark" />
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link7_dark.stl" />
      </geometry>
    </collision>
    <visual>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link7_steel.stl" />
      </geometry>
      <material name="steel" />
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://meshed_arm/meshes/panda_link7_steel.stl" />
      </geometry>
    </collision>
  </link>
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7" />
    <child link="panda_link8" />
    <origin xyz="0 0 0.107" rpy="0 0 0" />
  </joint>
  <link name="panda_link8" />
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8" />
    <child link="panda_hand" />
    <origin xyz="0 0 0" rpy="0 0 -0.785398" />
  </joint>
  <link name="panda_hand">
    <inertial>
      <origin xyz="0 0 0.066667" rpy="0 0 0" />
      <mass value="0.73" />
      <inertia ixx="0.00073" ixy="0" ixz="0" iyy="0.00073" iyz="0" izz="0.00073" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="meshed_arm/meshes/hand.obj" />
      </geometry>
    </visual>
  </link>
  <marionette damping="0.0215">
    <animate joint="panda_joint1" amplitude="0.9" period="8" />
    <animate joint="panda_joint2" amplitude="0.35" period="4" phase="1.5708" offset="-0.45" />
    <animate joint="panda_joint3" amplitude="0.3" period="8" phase="1.5708" />
    <animate joint="panda_joint4" amplitude="0.45" period="4" phase="1.5708" offset="-2.1" />
    <animate joint="panda_joint5" amplitude="0.3" period="6" />
    <animate joint="panda_joint6" amplitude="0.3" period="4" phase="-1.5708" offset="1.75" />
    <animate joint="panda_joint7" amplitude="1.0" period="5" offset="0.785" />
  </marionette>
</robot>
