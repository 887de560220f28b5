name: iiwa7
lengths_m:
  d_bs: 0.340
  d_se: 0.400
  d_ew: 0.400
  d_wf: 0.126
joint_limits_deg:
  lower: [-170, -120, -170, -120, -170, -120, -175]
  upper: [ 170,  120,  170,  120,  170,  120,  175]
joint_speed_limits_deg_s: [98, 98, 100, 130, 140, 180, 180]
joint_stiffness:
  kind: nominal        # nominal | identified
  source: >-
    Nominal, not measured: round values inside the 2-20 kNm/rad range that
    the literature reports for lightweight-robot joints (harmonic drive plus
    torque sensor), stiffer at the proximal joints. Neither seed gives
    numbers (seed 000 cites Testa 2017 for an identification). Replace with
    identified values for quantitative work; ratios between configurations
    and psi values are what the shipped studies compare.
  values_nm_per_rad: [15000, 15000, 8000, 8000, 4000, 3000, 3000]
tool:
  position_m: [0, 0, 0.15]
  rpy_deg: [0, 0, 0]
  collision:
    - {cylinder: {radius_m: 0.03, length_m: 0.12}, position_m: [0, 0, 0.06]}
    - {box: {size_m: [0.05, 0.02, 0.02]}, position_m: [0, 0, 0.13], rpy_deg: [0, 0, 45]}
    - {sphere: {radius_m: 0.01}, position_m: [0, 0, 0.15]}
