<?xml version="1.0"?>
<!-- An arm whose forearm and hand name each other as parent: a cycle, for the error tests. -->
<robot name="cycle">
  <link name="base"/>
  <link name="upper_arm"/>
  <link name="forearm"/>
  <link name="hand"/>
  <joint name="shoulder" type="continuous"><parent link="base"/><child link="upper_arm"/></joint>
  <joint name="elbow" type="continuous"><parent link="hand"/><child link="forearm"/></joint>
  <joint name="wrist" type="continuous"><parent link="forearm"/><child link="hand"/></joint>
</robot>
