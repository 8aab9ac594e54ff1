# Bad input: a blade change for a blade the rotor does not have.
rotor:
  omega: 30.0
  blades: 4
  blade_changes:
    - { blade: 5, set: { "root[2].damping": 0.0 } }
root:
  - offset: [0.3, 0, 0]
  - { hinge: flap, stiffness: 1.0e4 }
  - { hinge: lag, damping: 500.0 }
blade:
  axis: [{ x: 0, y: 0, z: 0 }, { x: 4, y: 0, z: 0 }]
  sections:
    - { s: 0, I00: 5, I20: 0.01, I02: 0.001, EA: 1e9, EI_flap: 1e5, EI_lag: 1e6, GJ: 1e4 }
    - { s: 4, I00: 5, I20: 0.01, I02: 0.001, EA: 1e9, EI_flap: 1e5, EI_lag: 1e6, GJ: 1e4 }
  mesh: { elements: 8 }
