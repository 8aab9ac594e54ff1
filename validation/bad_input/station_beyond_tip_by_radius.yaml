# Bad input: a point mass at r_R = 1.1, beyond the tip (R = 1.2 m: root offset 0.2 m, axis 1 m).
name: propeller-moment
rotor:
  omega: 100.0
  blades: 1
  gravity: [0, 0, 0]
  omega_profile:
    type: smooth_ramp
    omega: 6.0
    duration: 15.0
root:
  - offset: [0.2, 0, 0]
  - hinge: flap
    stiffness: 0.0
    damping: 0.0
    neutral_deg: 0.0
  - rotate: pitch
    angle_deg: 1.0
  - rigid_body: { mass: 1.0, cg: [0, 0, 0], inertia: [[0.01, 0, 0], [0, 0.02, 0], [0, 0, 0.03]] }
blade:
  axis:
    - { x: 0.0, y: 0.0, z: 0.0, twist_deg: 0.0 }
    - { x: 1.0, y: 0.0, z: 0.0, twist_deg: 0.0 }
  sections:
    - s: 0.0
      I00: 1.0
      I10: 0.0
      I01: 0.0
      I20: 0.1
      I02: 0.01
      I11: 0.0
      EA: 1.0e8
      EI_flap: 1.0e5
      EI_lag: 1.0e6
      EI_cross: 0.0
      GJ: 1.0e4
      tension_center: [0, 0]
      shear_center: [0, 0]
      EA_polar: 0.0
      GA: [0, 0]
    - s: 1.0
      I00: 1.0
      I10: 0.0
      I01: 0.0
      I20: 0.1
      I02: 0.01
      I11: 0.0
      EA: 1.0e8
      EI_flap: 1.0e5
      EI_lag: 1.0e6
      EI_cross: 0.0
      GJ: 1.0e4
      tension_center: [0, 0]
      shear_center: [0, 0]
      EA_polar: 0.0
      GA: [0, 0]
  point_masses:
    - { r_R: 1.1, mass: 0.5, offset: [0, 0.01, 0] }
  mesh:
    elements: 20
model:
  shape_functions: complemented
  geometric_stiffness: true
