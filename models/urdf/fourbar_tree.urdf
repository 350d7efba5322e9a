<?xml version="1.0"?>
<!-- The open tree of the Scene S4 (docs/theory.md) four-bar (libhamilton's own file, not
     from example-robot-data): crank AB and rocker DC hinged to the world,
     coupler BC hinged to the crank. The loop-closing hinge C cannot be
     written in URDF (a URDF is a tree); models/S4_fourbar_urdf.yaml adds it.
     Uniform rods of 1 kg/m, each link frame at its proximal end with x along
     the rod; hinge axes -y, so a joint angle turns x towards +z.
     Inertia: m r^2/2 axial (r = 0.001 m), m L^2/12 transverse. -->
<robot name="fourbar_tree">
  <link name="world"/>
  <joint name="A" type="continuous">
    <parent link="world"/>
    <child link="crank"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 -1 0"/>
  </joint>
  <link name="crank">
    <inertial>
      <origin xyz="0.15 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="1.5e-07" ixy="0" ixz="0" iyy="0.00225" iyz="0" izz="0.00225"/>
    </inertial>
  </link>
  <joint name="B" type="continuous">
    <parent link="crank"/>
    <child link="coupler"/>
    <origin xyz="0.3 0 0"/>
    <axis xyz="0 -1 0"/>
  </joint>
  <link name="coupler">
    <inertial>
      <origin xyz="0.5 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="5.0e-07" ixy="0" ixz="0" iyy="0.08333333333333333" iyz="0"
               izz="0.08333333333333333"/>
    </inertial>
  </link>
  <joint name="D" type="continuous">
    <parent link="world"/>
    <child link="rocker"/>
    <origin xyz="1 0 0"/>
    <axis xyz="0 -1 0"/>
  </joint>
  <link name="rocker">
    <inertial>
      <origin xyz="0.4 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="4.0e-07" ixy="0" ixz="0" iyy="0.042666666666666665" iyz="0"
               izz="0.042666666666666665"/>
    </inertial>
  </link>
</robot>
