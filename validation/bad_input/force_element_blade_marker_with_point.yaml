# Bad input: a marker on the blade given a point (it takes s and offset).
rotor: { omega: 30.0 }
root:
  - offset: [0.3, 0, 0]
  - { hinge: flap, stiffness: 1.0e4 }
  - { hinge: pitch, name: horn }
blade:
  axis: [{ x: 0, y: 0, z: 0 }, { x: 4, y: 0, z: 0 }]
  sections:
    - { s: 0, I00: 5, I20: 0.01, I02: 0.001, EA: 1e9, EI_flap: 1e5, EI_lag: 1e6, GJ: 1e4 }
    - { s: 4, I00: 5, I20: 0.01, I02: 0.001, EA: 1e9, EI_flap: 1e5, EI_lag: 1e6, GJ: 1e4 }
  mesh: { elements: 8 }
force_elements:
  - name: pitch_link
    type: spring_damper
    from: { body: hub, point: [0.4, 0.1, -0.2] }
    to: { body: blade, point: [0.1, 0.1, 0] }
    stiffness: 1.0e6
