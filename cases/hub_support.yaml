# A four-bladed articulated rotor on a hub support: each blade on a flap and a lag hinge with
# a lag damper, the hub on the airframe's springs and dampers in the rotor plane (x, y) and
# vertically (z). The support's masses are the airframe's share at the hub, the rotor's
# excluded; the blades are nearly rigid (their lowest bending frequency is far above the hinge
# and support modes), as in the classical ground-resonance model.
#
# The lag hinge sits e = 0.3048 m from the hub centre with no spring: the lag frequency is
# nu = sqrt(3 e / (2 (R - e))) = 0.25 per rev, so the regressing lag mode in the non-rotating
# frame, (1 - nu) omega, meets the support's x mode (12.2 rad/s) near omega = 16 rad/s and its
# y mode (18.4 rad/s) near 24.5 rad/s.
#
# A collective tip load after 0.2 s sets the hub bouncing on its vertical spring with the
# blades' collective flap; the rotor's symmetry keeps x and y at rest. With the blade change
# below un-commented (blade 4's lag damper inoperative) the blades differ, the load moves the
# hub in the plane too, and at this speed that motion grows (about e^(0.45 t) over 10 s):
# ground resonance. At 16 rad/s it decays.
# Try: rotorbeam equilibrium cases/hub_support.yaml
#      rotorbeam simulate cases/hub_support.yaml --t-end 2 --dt 0.005 --out hub-support
name: hub-support-rotor
rotor:
  omega: 21.9
  blades: 4
  gravity: [0, 0, -9.81]
  # blade_changes:
  #   - { blade: 4, set: { "root[2].damping": 0.0 } }
hub:
  support:
    x: { mass: 8026.6, stiffness: 1.2405e6, damping: 51078.7 }   # kg, N/m, N s/m
    y: { mass: 3283.6, stiffness: 1.2405e6, damping: 25539.4 }
    z: { mass: 5000.0, stiffness: 4.0e6, damping: 2.0e4 }
root:
  - offset: [0.3048, 0, 0]
  - hinge: flap
  - hinge: lag
    damping: 4067.5         # N m s/rad, the lag damper
blade:
  axis:
    - { x: 0.0, y: 0.0, z: 0.0 }
    - { x: 7.3152, y: 0.0, z: 0.0 }
  sections:
    - { s: 0.0, I00: 12.97, I20: 0.02, I02: 0.002, EA: 1.0e10, EI_flap: 1.0e8,
        EI_lag: 1.0e9, GJ: 1.0e7 }
    - { s: 7.3152, I00: 12.97, I20: 0.02, I02: 0.002, EA: 1.0e10, EI_flap: 1.0e8,
        EI_lag: 1.0e9, GJ: 1.0e7 }
  loads:
    - { s: 7.3152, force: [0, 0, 500.0], time: { type: pulse, start: 0.2, duration: 0.05 } }
  mesh:
    elements: 6
