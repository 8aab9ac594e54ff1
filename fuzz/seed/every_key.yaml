# Every key of the case file (docs/case-file.md) once, block style, but the hinge and rigid-body root
# steps (root_chain.yaml).
name: every-key
rotor:
  omega: 40.0
  blades: 3
  gravity: [0, 0, -9.81]
  omega_profile:
    type: smooth_ramp
    omega: 6.0
    duration: 15.0
root:
  - offset: [0.2, 0, 0]
  - rotate: pitch
    angle_deg: 8.0
  - rotate: cone
    angle_deg: 2.5
  - rotate: sweep
    angle_deg: -1.0
blade:
  axis:
    - { x: 0.0, y: 0.0, z: 0.0, twist_deg: 0.0 }
    - { x: 4.0, y: 0.0, z: 0.0, twist_deg: -6.0 }
    - { x: 5.0, y: -0.2, z: 0.05, twist_deg: -8.0 }
  sections:
    - s: 0.0
      I00: 8.0
      I10: 0.05
      I01: 0.01
      I20: 0.2
      I02: 0.01
      I11: 0.001
      EA: 4.0e8
      EI_flap: 2.0e5
      EI_lag: 5.0e6
      EI_cross: 1.0e4
      GJ: 3.0e4
      tension_center: [0.01, 0.0]
      shear_center: [-0.01, 0.001]
      EA_polar: 150.0
      GA: [1.0e7, 2.0e7]
    - { s: 2.0, I00: 8.0, EA: 4.0e8, EI_flap: 2.0e5, EI_lag: 5.0e6, GJ: 3.0e4, GA: [1.0e7, 2.0e7] }
    - { s: 2.0, I00: 6.0, EA: 3.0e8, EI_flap: 1.5e5, EI_lag: 4.0e6, GJ: 2.0e4, GA: [1.0e7, 2.0e7] }
    - { s: 5.021028892833106, I00: 5.0, EA: 3.0e8, EI_flap: 1.5e5, EI_lag: 4.0e6, GJ: 2.0e4, GA: [1.0e7, 2.0e7] }
  point_masses:
    - { s: 5.0, mass: 0.5, offset: [0, 0.02, 0] }
    - { s: 1.0, mass: 0.1 }
  mesh:
    elements: 12
model:
  shape_functions: translational
  geometric_stiffness: false
