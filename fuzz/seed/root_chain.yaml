# The root chain's hinge and rigid-body steps.
rotor: {omega: 30.0, blades: 4}
root:
  - offset: [0.2, 0, 0]
  - hinge: flap
    stiffness: 10.0
    damping: 0.5
    neutral_deg: 2.0
  - rigid_body: { mass: 1.5, cg: [0.01, 0, 0], inertia: [[0.1, 0, 0], [0, 0.2, 0], [0, 0, 0.3]] }
  - hinge: lag
  - rotate: pitch
    angle_deg: 5.0
blade:
  axis: [{x: 0, y: 0, z: 0}, {x: 3, y: 0, z: 0}]
  sections:
    - {s: 0, I00: 5.0, EA: 1.0e8, EI_flap: 1.0e5, EI_lag: 1.0e6, GJ: 1.0e4}
    - {s: 3, I00: 4.0, EA: 1.0e8, EI_flap: 1.0e5, EI_lag: 1.0e6, GJ: 1.0e4}
  mesh: {elements: 6}
