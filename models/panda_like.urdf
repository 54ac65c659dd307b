<?xml version="1.0"?>
<!-- Panda-like 7-DOF arm (bundled with Marionette): the kinematics and joint limits of
     Franka Emika's Panda as in franka_description (link offsets 0.333, 0.316, 0.0825,
     0.384, 0.088, flange 0.107), standing on the floor; simple coloured primitives
     instead of the meshes, and the gripper's fingers fixed open. -->
<robot name="panda_like">
  <material name="white"><color rgba="0.94 0.94 0.93 1"/></material>
  <material name="dark"><color rgba="0.2 0.21 0.23 1"/></material>
  <material name="steel"><color rgba="0.6 0.62 0.65 1"/></material>

  <link name="panda_link0">
    <inertial>
      <origin xyz="-0.015 0 0.083333" rpy="0 0 0"/>
      <mass value="2.92"/>
      <inertia ixx="0.00292" ixy="0" ixz="0" iyy="0.00292" iyz="0" izz="0.00292"/>
    </inertial>
    <visual>
      <origin xyz="-0.045 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.25 0.2 0.06"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.07" rpy="0 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.075" length="0.14"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.15" rpy="0 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.07" length="0.02"/></geometry>
      <material name="dark"/>
    </visual>
  </link>

  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link1">
    <inertial>
      <origin xyz="0 0.024167 -0.034333" rpy="0 0 0"/>
      <mass value="4.97"/>
      <inertia ixx="0.00497" ixy="0" ixz="0" iyy="0.00497" iyz="0" izz="0.00497"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.103" rpy="0 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.064" length="0.14"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 -1.5707963267948966 0"/>
      <geometry><cylinder radius="0.066" length="0.14"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0 0.0725 0" rpy="0 -1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.005"/></geometry>
      <material name="dark"/>
    </visual>
  </link>

  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link2">
    <inertial>
      <origin xyz="0 -0.17575 0" rpy="0 0 0"/>
      <mass value="0.646"/>
      <inertia ixx="0.000646" ixy="0" ixz="0" iyy="0.000646" iyz="0" izz="0.000646"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.127 0" rpy="0 1.5707963267948966 -1.5707963267948966"/>
      <geometry><cylinder radius="0.058" length="0.18"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0 -0.2245 0" rpy="0 1.5707963267948966 -1.5707963267948966"/>
      <geometry><cylinder radius="0.056" length="0.015"/></geometry>
      <material name="dark"/>
    </visual>
  </link>

  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link3">
    <inertial>
      <origin xyz="0.020625 0 -0.04775" rpy="0 0 0"/>
      <mass value="3.228"/>
      <inertia ixx="0.003228" ixy="0" ixz="0" iyy="0.003228" iyz="0" izz="0.003228"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0565" rpy="0 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.058" length="0.055"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0.04125 0 -0.039" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.052" length="0.0825"/></geometry>
      <material name="white"/>
    </visual>
  </link>

  <!-- the elbow only bends one way: its range excludes 0, so the rest pose is clamped to -0.0698 -->
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link4">
    <inertial>
      <origin xyz="-0.01375 0.013667 -0.0215" rpy="0 0 0"/>
      <mass value="3.587"/>
      <inertia ixx="0.003587" ixy="0" ixz="0" iyy="0.003587" iyz="0" izz="0.003587"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="3.141592653589793 0 1.5707963267948966"/>
      <geometry><cylinder radius="0.058" length="0.124"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0 0 -0.0645" rpy="3.141592653589793 0 1.5707963267948966"/>
      <geometry><cylinder radius="0.045" length="0.005"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="-0.04125 0.041 0" rpy="0 -1.5707963267948966 0"/>
      <geometry><cylinder radius="0.052" length="0.0825"/></geometry>
      <material name="white"/>
    </visual>
  </link>

  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="panda_link5">
    <inertial>
      <origin xyz="0 0 -0.168667" rpy="0 0 0"/>
      <mass value="1.226"/>
      <inertia ixx="0.001226" ixy="0" ixz="0" iyy="0.001226" iyz="0" izz="0.001226"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.323" rpy="0 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.054" length="0.02"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0 0 -0.183" rpy="0 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.052" length="0.26"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 -1.5707963267948966 0"/>
      <geometry><cylinder radius="0.056" length="0.12"/></geometry>
      <material name="white"/>
    </visual>
  </link>

  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.61"/>
  </joint>
  <link name="panda_link6">
    <inertial>
      <origin xyz="0.044 0.013 -0.021" rpy="0 0 0"/>
      <mass value="1.666"/>
      <inertia ixx="0.001666" ixy="0" ixz="0" iyy="0.001666" iyz="0" izz="0.001666"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.063" rpy="3.141592653589793 0 1.5707963267948966"/>
      <geometry><cylinder radius="0.045" length="0.006"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0.044 0.027 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.045" length="0.088"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0.088 0.012 0" rpy="3.141592653589793 1.5707963267948966 1.5707963267948966"/>
      <geometry><cylinder radius="0.048" length="0.09"/></geometry>
      <material name="white"/>
    </visual>
  </link>

  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="panda_link7">
    <inertial>
      <origin xyz="0 0 0.079" rpy="0 0 0"/>
      <mass value="0.735"/>
      <inertia ixx="0.000735" ixy="0" ixz="0" iyy="0.000735" iyz="0" izz="0.000735"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0605" rpy="0 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.04" length="0.055"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.0975" rpy="0 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.031" length="0.019"/></geometry>
      <material name="steel"/>
    </visual>
  </link>

  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <!-- the flange, 0.107 m along link 7's z -->
  <link name="panda_link8"/>

  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8"/>
    <child link="panda_hand"/>
    <origin xyz="0 0 0" rpy="0 0 -0.785398"/>
  </joint>
  <!-- a gripper with its fingers fixed open -->
  <link name="panda_hand">
    <inertial>
      <origin xyz="0 0 0.066667" rpy="0 0 0"/>
      <mass value="0.73"/>
      <inertia ixx="0.00073" ixy="0" ixz="0" iyy="0.00073" iyz="0" izz="0.00073"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.06 0.2 0.055"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0 -0.03 0.085" rpy="0 0 0"/>
      <geometry><box size="0.02 0.018 0.055"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0 0.03 0.085" rpy="0 0 0"/>
      <geometry><box size="0.02 0.018 0.055"/></geometry>
      <material name="dark"/>
    </visual>
  </link>

  <!-- Marionette extension (other URDF readers ignore it): IK damping (from marionette
       damping-study) and the FK demo: the arm sweeps around its ready pose (0, -45, 0, -135, 0,
       90, 45 degrees), turning its hand -->
  <marionette damping="0.0215">
    <animate joint="panda_joint1" amplitude="0.9" period="8"/>
    <animate joint="panda_joint2" amplitude="0.35" period="4" phase="1.5708" offset="-0.45"/>
    <animate joint="panda_joint3" amplitude="0.3" period="8" phase="1.5708"/>
    <animate joint="panda_joint4" amplitude="0.45" period="4" phase="1.5708" offset="-2.1"/>
    <animate joint="panda_joint5" amplitude="0.3" period="6"/>
    <animate joint="panda_joint6" amplitude="0.3" period="4" phase="-1.5708" offset="1.75"/>
    <animate joint="panda_joint7" amplitude="1.0" period="5" offset="0.785"/>
  </marionette>
</robot>
