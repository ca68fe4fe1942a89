#pragma once
// A small URDF with every joint kind, for hand-computed kinematics.
namespace anthroplan::test {

// base --j1 (revolute z, at z=0.5)--> upper --j2 (revolute y, at x=0.3)--> lower --fixed (x=0.2)--> tool
// lower --j3 (prismatic x)--> slider;  upper --j4 (revolute z, mimics j1: 2 q + 0.1)--> flag;
// upper --j5 (continuous x)--> spinner
inline const char* kTinyArmUrdf = R"(<?xml version="1.0"?>
<robot name="tiny">
  <link name="base"><collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link>
  <link name="upper"><collision><origin xyz="0.15 0 0"/><geometry><box size="0.3 0.05 0.05"/></geometry></collision></link>
  <link name="lower"><collision><origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.02" length="0.2"/></geometry></collision></link>
  <link name="tool"><collision><geometry><sphere radius="0.03"/></geometry></collision></link>
  <link name="slider"/>
  <link name="flag"/>
  <link name="spinner"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="upper"/><origin xyz="0 0 0.5"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="upper"/><child link="lower"/><origin xyz="0.3 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="tool_fixed" type="fixed"><parent link="lower"/><child link="tool"/><origin xyz="0.2 0 0"/></joint>
  <joint name="j3" type="prismatic"><parent link="lower"/><child link="slider"/><axis xyz="1 0 0"/><limit lower="0" upper="0.1" effort="1" velocity="1"/></joint>
  <joint name="j4" type="revolute"><parent link="upper"/><child link="flag"/><axis xyz="0 0 1"/><limit lower="-7" upper="7" effort="1" velocity="1"/><mimic joint="j1" multiplier="2" offset="0.1"/></joint>
  <joint name="j5" type="continuous"><parent link="upper"/><child link="spinner"/><axis xyz="1 0 0"/></joint>
</robot>
)";

}  // namespace anthroplan::test
