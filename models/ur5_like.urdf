<?xml version="1.0"?>
<!-- UR5-like 6-DOF arm (bundled with Marionette): the kinematics of Universal Robots'
     UR5 as in ROS's ur_description (DH d1 0.089159, a2 0.425, a3 0.39225, d4 0.10915,
     d5 0.09465, d6 0.0823), joint limits +-2 pi (elbow +-pi), on a 0.6 m pedestal;
     simple coloured primitives instead of the meshes. At q = 0 the arm reaches out
     horizontally along +x. -->
<robot name="ur5_like">
  <material name="silver"><color rgba="0.8 0.82 0.84 1"/></material>
  <material name="ur_blue"><color rgba="0.3 0.55 0.8 1"/></material>
  <material name="dark"><color rgba="0.22 0.23 0.25 1"/></material>
  <material name="steel"><color rgba="0.55 0.57 0.6 1"/></material>

  <!-- the pedestal the arm stands on (not part of the UR5's own chain) -->
  <link name="world">
    <visual>
      <origin xyz="0 0 0.31" rpy="0 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.085" length="0.58"/></geometry>
      <material name="steel"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.36 0.36 0.02"/></geometry>
      <material name="dark"/>
    </visual>
  </link>

  <!-- base_link to tool0 is the UR5's kinematic chain (TRAC-IK measures it) -->
  <joint name="pedestal_mount" type="fixed">
    <parent link="world"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.6" rpy="0 0 0"/>
  </joint>
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.076" length="0.05"/></geometry>
      <material name="dark"/>
    </visual>
  </link>

  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.089159" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185" upper="6.283185" effort="150" velocity="3.15"/>
  </joint>
  <link name="shoulder_link">
    <inertial>
      <origin xyz="0 0.079 0.01473" rpy="0 0 0"/>
      <mass value="3.7"/>
      <inertia ixx="0.0037" ixy="0" ixz="0" iyy="0.0037" iyz="0" izz="0.0037"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.002921" rpy="0 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.062" length="0.094159"/></geometry>
      <material name="silver"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.056" rpy="0 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.062" length="0.012"/></geometry>
      <material name="ur_blue"/>
    </visual>
    <visual>
      <origin xyz="0 0.11 0" rpy="0 -1.5707963267948966 0"/>
      <geometry><cylinder radius="0.062" length="0.18"/></geometry>
      <material name="silver"/>
    </visual>
    <visual>
      <origin xyz="0 0.206 0" rpy="0 -1.5707963267948966 0"/>
      <geometry><cylinder radius="0.062" length="0.012"/></geometry>
      <material name="ur_blue"/>
    </visual>
  </link>

  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0.13585 0" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.283185" upper="6.283185" effort="150" velocity="3.15"/>
  </joint>
  <link name="upper_arm_link">
    <inertial>
      <origin xyz="0 0.0181 0.356667" rpy="0 0 0"/>
      <mass value="8.393"/>
      <inertia ixx="0.008393" ixy="0" ixz="0" iyy="0.008393" iyz="0" izz="0.008393"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.22" rpy="0 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.046" length="0.34"/></geometry>
      <material name="silver"/>
    </visual>
    <visual>
      <origin xyz="0 -0.00585 0.425" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.058" length="0.12"/></geometry>
      <material name="silver"/>
    </visual>
    <visual>
      <origin xyz="0 0.06015 0.425" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.058" length="0.012"/></geometry>
      <material name="ur_blue"/>
    </visual>
  </link>

  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="0 -0.1197 0.425" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141593" upper="3.141593" effort="150" velocity="3.15"/>
  </joint>
  <link name="forearm_link">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="2.275"/>
      <inertia ixx="0.002275" ixy="0" ixz="0" iyy="0.002275" iyz="0" izz="0.002275"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
      <material name="silver"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.2" rpy="0 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.038" length="0.33"/></geometry>
      <material name="silver"/>
    </visual>
  </link>

  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="0 0 0.39225" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.283185" upper="6.283185" effort="28" velocity="3.2"/>
  </joint>
  <link name="wrist_1_link">
    <inertial>
      <origin xyz="0 -0.03415 0" rpy="0 0 0"/>
      <mass value="1.219"/>
      <inertia ixx="0.001219" ixy="0" ixz="0" iyy="0.001219" iyz="0" izz="0.001219"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.00115 0" rpy="0 -1.5707963267948966 0"/>
      <geometry><cylinder radius="0.044" length="0.12"/></geometry>
      <material name="silver"/>
    </visual>
    <visual>
      <origin xyz="0 -0.06715 0" rpy="0 -1.5707963267948966 0"/>
      <geometry><cylinder radius="0.044" length="0.012"/></geometry>
      <material name="ur_blue"/>
    </visual>
  </link>

  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 0.093 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185" upper="6.283185" effort="28" velocity="3.2"/>
  </joint>
  <link name="wrist_2_link">
    <inertial>
      <origin xyz="0 0 -0.028" rpy="0 0 0"/>
      <mass value="1.219"/>
      <inertia ixx="0.001219" ixy="0" ixz="0" iyy="0.001219" iyz="0" izz="0.001219"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.044" length="0.1"/></geometry>
      <material name="silver"/>
    </visual>
    <visual>
      <origin xyz="0 0 -0.056" rpy="0 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.044" length="0.012"/></geometry>
      <material name="ur_blue"/>
    </visual>
  </link>

  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0 0.09465" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.283185" upper="6.283185" effort="28" velocity="3.2"/>
  </joint>
  <link name="wrist_3_link">
    <inertial>
      <origin xyz="0 0.044325 0" rpy="0 0 0"/>
      <mass value="0.1879"/>
      <inertia ixx="0.000188" ixy="0" ixz="0" iyy="0.000188" iyz="0" izz="0.000188"/>
    </inertial>
    <visual>
      <origin xyz="0 0.0125 0" rpy="0 -1.5707963267948966 0"/>
      <geometry><cylinder radius="0.044" length="0.115"/></geometry>
      <material name="silver"/>
    </visual>
    <visual>
      <origin xyz="0 0.07615 0" rpy="0 -1.5707963267948966 0"/>
      <geometry><cylinder radius="0.032" length="0.0123"/></geometry>
      <material name="dark"/>
    </visual>
  </link>

  <joint name="wrist_3_tool0" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="tool0"/>
    <origin xyz="0 0.0823 0" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <!-- the flange frame, z out of the tool flange; a two-finger gripper -->
  <link name="tool0">
    <inertial>
      <origin xyz="0 0 0.0775" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0004"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 -1.5707963267948966"/>
      <geometry><cylinder radius="0.04" length="0.05"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.065" rpy="1.5707963267948966 0 -3.141592653589793"/>
      <geometry><box size="0.12 0.03 0.04"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <origin xyz="0.045 0 0.11" rpy="1.5707963267948966 0 -3.141592653589793"/>
      <geometry><box size="0.016 0.06 0.03"/></geometry>
      <material name="steel"/>
    </visual>
    <visual>
      <origin xyz="-0.045 0 0.11" rpy="1.5707963267948966 0 -3.141592653589793"/>
      <geometry><box size="0.016 0.06 0.03"/></geometry>
      <material name="steel"/>
    </visual>
  </link>

  <!-- Marionette extension (other URDF readers ignore it): IK damping (from marionette
       damping-study) and the FK demo, a pick-and-place sweep -->
  <marionette damping="0.0215">
    <animate joint="shoulder_pan_joint" amplitude="0.9" period="8"/>
    <animate joint="shoulder_lift_joint" amplitude="0.35" period="4" phase="1.5708" offset="-0.9"/>
    <animate joint="elbow_joint" amplitude="0.45" period="4" phase="1.5708" offset="1.3"/>
    <animate joint="wrist_1_joint" amplitude="0.3" period="4" phase="-1.5708" offset="-1.95"/>
    <animate joint="wrist_2_joint" amplitude="0.4" period="8" offset="-1.5708"/>
    <animate joint="wrist_3_joint" amplitude="1.2" period="5"/>
  </marionette>
</robot>
