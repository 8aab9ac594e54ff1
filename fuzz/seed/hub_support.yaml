rotor:
  omega: 20.0
  blades: 3
  gravity: [0, 0, -9.81]
  blade_changes:
    - { blade: 2, set: { "root[1].damping": 0.0, "blade.sections[*].I00": 5.5 } }
    - { blade: 3, set: { "blade.sections[1].GJ": 2.0e4, "root[0].offset": [0.31, 0, 0] } }
hub:
  support:
    x: { mass: 500.0, stiffness: 1.0e6, damping: 2.0e3 }
    y: { mass: 400.0, stiffness: 1.2e6 }
    z: { mass: 600.0, stiffness: 3.0e6, damping: 1.0e3 }
    roll: { inertia: 80.0, stiffness: 2.0e5, damping: 50.0 }
    pitch: { inertia: 90.0, stiffness: 2.5e5 }
root:
  - offset: [0.3, 0, 0]
  - { hinge: lag, damping: 400.0 }
blade:
  axis: [{ x: 0, y: 0, z: 0 }, { x: 4, y: 0, z: 0 }]
  sections:
    - { s: 0, I00: 5, I20: 0.01, I02: 0.001, EA: 1e9, EI_flap: 1e5, EI_lag: 1e6, GJ: 1e4 }
    - { s: 4, I00: 5, I20: 0.01, I02: 0.001, EA: 1e9, EI_flap: 1e5, EI_lag: 1e6, GJ: 1e4 }
  mesh: { elements: 4 }
