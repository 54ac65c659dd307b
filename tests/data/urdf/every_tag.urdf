<?xml version="1.0"?>
<!-- Every tag Marionette's URDF importer reads, for tests/core/urdf_import_test.cpp. The expected
     values in that test were computed independently of Marionette (see the comment there). -->
<robot name="every_tag">
  <material name="red">
    <color rgba="1 0 0 1"/>
  </material>
  <material name="textured">
    <texture filename="wood.png"/>
  </material>

  <link name="base">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry>
        <box size="0.4 0.3 0.1"/>
      </geometry>
      <material name="red"/>
    </visual>
    <collision>
      <geometry>
        <box size="1 1 1"/>
      </geometry>
    </collision>
  </link>

  <joint name="yaw" type="revolute">
    <parent link="base"/>
    <child link="turret"/>
    <origin xyz="0 0 0.1" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="2" effort="10" velocity="1"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>

  <link name="turret">
    <visual>
      <!-- a cylinder along the turret's x axis, which is the world's +y at rest -->
      <origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry>
        <cylinder radius="0.05" length="0.2"/>
      </geometry>
      <material name="green">
        <color rgba="0 1 0 1"/>
      </material>
    </visual>
  </link>

  <joint name="lift" type="prismatic">
    <parent link="turret"/>
    <child link="slider"/>
    <origin xyz="0.2 0 0"/>
    <axis xyz="0 0 2"/>
    <limit lower="0" upper="0.5" effort="100" velocity="0.2"/>
  </joint>

  <link name="slider">
    <visual>
      <geometry>
        <sphere radius="0.04"/>
      </geometry>
      <!-- defined inside the turret's visual: named materials are usable anywhere -->
      <material name="green"/>
    </visual>
  </link>

  <joint name="spin" type="continuous">
    <parent link="slider"/>
    <child link="wheel"/>
    <origin xyz="0 0 0.1" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>

  <link name="wheel">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.08" length="0.02"/>
      </geometry>
      <!-- a material with a texture and no colour: the default grey -->
      <material name="textured"/>
    </visual>
  </link>

  <joint name="tool_mount" type="fixed">
    <parent link="wheel"/>
    <child link="tool"/>
    <origin xyz="0.1 0.02 0.03" rpy="0.3 -0.2 0.5"/>
  </joint>

  <link name="tool">
    <visual>
      <origin xyz="0.05 0 0" rpy="0.1 0.2 0.3"/>
      <geometry>
        <box size="0.1 0.02 0.03"/>
      </geometry>
    </visual>
  </link>

  <!-- no <axis>: URDF's default is x -->
  <joint name="camera_tilt" type="revolute">
    <parent link="base"/>
    <child link="camera"/>
    <origin xyz="-0.15 0 0.1"/>
    <limit lower="-0.5" upper="0.5" effort="1" velocity="1"/>
    <mimic joint="yaw" multiplier="1" offset="0"/>
  </joint>

  <!-- drawn with a mesh only: capsules between joints stand in for it -->
  <link name="camera">
    <visual>
      <geometry>
        <mesh filename="package://cameras/meshes/camera.dae" scale="1 1 1"/>
      </geometry>
      <material name="red"/>
    </visual>
  </link>

  <joint name="lens_mount" type="fixed">
    <parent link="camera"/>
    <child link="lens"/>
    <origin xyz="0 0 0.05"/>
  </joint>

  <!-- a frame without geometry -->
  <link name="lens"/>

  <transmission name="ignored">
    <type>transmission_interface/SimpleTransmission</type>
  </transmission>

  <marionette damping="0.002">
    <animate joint="yaw" amplitude="0.5" period="4" phase="0.25" offset="0.1"/>
    <animate joint="lift" amplitude="0.1" period="2" offset="0.2"/>
  </marionette>
</robot>
