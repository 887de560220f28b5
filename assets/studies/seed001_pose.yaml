# Seed 001 (Capetti 2018): the pose of its figs. 2.18 and 2.22 — flange at
# [-0.1, -0.1, 0.8] m with Rot(x0, 90°) — and a short path through it in the
# spirit of fig. 4.11 (the seed does not give that trajectory): 0.3 m along
# x0 at y = -0.1 m, z = 0.8 m, the pose at its middle, 31 points 1 cm apart.
# All eight configurations are allowed; the metric is seed 001's total index
# c_TOT (eq. (4.10)) with equal priority p = 0.5.
# Format: see seed000_thin_wall.yaml.
name: seed001_pose
description: >-
  Seed 001 §2.4 and ch. 4: the eight configurations of the fig. 2.18 pose,
  their feasible arcs and indices, and the configuration/psi sequence along
  a short path under the iiwa 7's joint-speed limits (§4.5).

robot: iiwa7

path:
  type: line
  start_m: [-0.25, -0.1, 0.8]
  end_m: [0.05, -0.1, 0.8]
  points: 31

orientation:
  rpy_deg: [90, 0, 0]

configuration:
  gc: all

metric:
  kind: c_tot
  priority: 0.5

tool_speed_m_s: 0.05

map:
  x_m: [-0.6, 0.6, 41]
  z_m: [0.2, 1.1, 31]
  psi_deg: [0, 90, -90, 180]

profile:
  x_m: -0.25
  z_m: 0.8
  psi_deg: [0, 60, 120, -60, -120]

planner:
  resolution_deg: 1.0
  objective: sum
  allow_configuration_change: true

# Issue 15: the robot stands on its table (z = 0); self-collision is checked.
environment: {floor_z_m: 0.0}
