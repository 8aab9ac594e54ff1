# Bad input: a support direction that does not exist (yaw is the hub's spin, prescribed).
rotor: { omega: 30.0, blades: 3 }
hub:
  support:
    yaw: { inertia: 80.0, stiffness: 2.0e5 }
blade:
  axis: [{ x: 0, y: 0, z: 0 }, { x: 4, y: 0, z: 0 }]
  sections:
    - { s: 0, I00: 5, I20: 0.01, I02: 0.001, EA: 1e9, EI_flap: 1e5, EI_lag: 1e6, GJ: 1e4 }
    - { s: 4, I00: 5, I20: 0.01, I02: 0.001, EA: 1e9, EI_flap: 1e5, EI_lag: 1e6, GJ: 1e4 }
  mesh: { elements: 8 }
