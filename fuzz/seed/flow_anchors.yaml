{name: flow, rotor: {omega: 0, gravity: &g [0, 0, -9.81], omega_profile: {type: table, points: [[0, 0], [1.5, 10], [3, 10]]}},
 root: [{offset: [0.1, 0, 0]}, {rotate: pitch, angle_deg: -10}],
 blade: {axis: [{x: 0, y: 0, z: 0}, {x: 1, y: 0, z: 0}, {x: 2, y: 0.1, z: 0}],
  sections: [&st {s: 0, I00: 2, I20: 0.01, I02: 0.001, EA: 1.0e8, EI_flap: 1.0e4, EI_lag: 1.0e5, GJ: 1.0e3}],
  mesh: {nodes_s: [0, 0.5, 1, 1.5, 2.004987562112089]}},
 model: {shape_functions: complemented}}
