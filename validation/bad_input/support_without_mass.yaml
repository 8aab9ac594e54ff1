# Bad input: a direction of the hub support without its mass.
rotor: { omega: 30.0, blades: 3 }
hub:
  support:
    x: { stiffness: 1.0e6, damping: 1.0e3 }
blade:
  axis: [{ x: 0, y: 0, z: 0 }, { x: 4, y: 0, z: 0 }]
  sections:
    - { s: 0, I00: 5, I20: 0.01, I02: 0.001, EA: 1e9, EI_flap: 1e5, EI_lag: 1e6, GJ: 1e4 }
    - { s: 4, I00: 5, I20: 0.01, I02: 0.001, EA: 1e9, EI_flap: 1e5, EI_lag: 1e6, GJ: 1e4 }
  mesh: { elements: 8 }
