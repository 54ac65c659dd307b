<?xml version="1.0"?>
<package format="3">
  <name>meshed_arm</name>
  <version>1.0.0</version>
  <description>Meshes of Marionette's bundled meshed arm (scripts/make_meshed_arm.py)</description>
  <maintainer email="none@example.com">Marionette</maintainer>
  <license>MIT</license>
</package>
