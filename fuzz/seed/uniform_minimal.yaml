rotor: {omega: 10.0}
blade:
  axis: [{x: 0, y: 0, z: 0}, {x: 2, y: 0, z: 0}]
  sections:
    - {s: 1.0, I00: 1.0, EA: 1.0e8, EI_flap: 1.0e5, EI_lag: 1.0e6, GJ: 1.0e4}
  mesh: {elements: 4}
