# Scene S4 (docs/theory.md), the four-bar of models/S4_fourbar.yaml, written as a URDF
# tree (models/urdf/fourbar_tree.urdf: hinges A, B, D) plus what URDF cannot
# say, added here: the loop-closing hinge C, the initial joint angles and
# rates, and the run. The URDF's link names are the bodies of this file.
#
# Joint angles are URDF joint positions: A and D absolute (phi_2, phi_4), B
# relative (phi_3 - phi_2). docs/theory.md, scenes's initial state: phi_2 = 60 deg,
# dphi_2/dt = 2 rad/s, the rest on the open branch (as in S4_fourbar.yaml).
name: S4_fourbar_urdf
description: >-
  The S4 crank-rocker four-bar from a URDF tree with the loop closed in YAML,
  under gravity.

include:
  urdf: urdf/fourbar_tree.urdf          # relative to this file
  gravity: [0.0, 0.0, -9.81]            # m/s^2 (true: this value; false: none)
  joint_positions:                      # rad
    A: 1.0471975511965976               # phi_2
    B: -0.4765846341745583              # phi_3 - phi_2
    D: 1.581333937590354                # phi_4
  joint_velocities:                     # rad/s
    A: 2.0
    B: -2.36054449844301845
    D: 0.4061073795569093

joints:
  - name: C
    type: in_plane_revolute             # loop closure (see S4_fourbar.yaml for why in-plane)
    bodies: [coupler, rocker]           # URDF links
    frame_A: {position: [1.0, 0.0, 0.0], axis: [0, -1, 0]}   # coupler's distal end
    frame_B: {position: [0.8, 0.0, 0.0], axis: [0, -1, 0]}   # rocker's distal end

simulation:
  scheme: endpoint
  dt: 0.001                             # s
  duration: 20.0                        # s
  energy_scale: 16.9713                 # J, as S4_fourbar.yaml
