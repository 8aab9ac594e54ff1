# Ground resonance of a four-bladed articulated rotor: each blade on a flap and a lag hinge
# with a lag damper, the hub on the airframe's springs and dampers in the rotor plane. The
# support's masses are the airframe's share at the hub, the rotor's excluded (the support's data
# of the classical example in Johnson, Rotorcraft Aeromechanics, 2013, ch. 16; here with
# uniform elastic blades and a stronger lag damper). docs/ground-resonance.md has the diagrams.
#
# The lag hinge sits e = 0.3048 m from the hub centre with no spring: the lag frequency is
# close to nu = sqrt(3 e / (2 (R - e))) = 0.25 per rev, so the regressing lag mode in the
# non-rotating frame, (1 - nu) omega, meets the support's x mode (about 12 rad/s) near
# omega = 16 rad/s and its y mode (about 18 rad/s) near 24.5 rad/s.
#
#   rotorbeam stability cases/ground_resonance.yaml --omega-range 5:35:31 --out gr
#
# draws the modes' frequencies and real parts over the speed: with the lag dampers the rotor
# is stable at every speed. With the blade change below un-commented (blade 4's lag damper
# inoperative) the blades differ, Floquet theory applies (chosen by --method auto), and the
# rotor is unstable around the crossings.
name: ground-resonance
rotor:
  omega: 27.0
  blades: 4
  gravity: [0, 0, -9.81]
  # blade_changes:
  #   - { blade: 4, set: { "root[2].damping": 0.0 } }
hub:
  support:
    x: { mass: 8026.6, stiffness: 1.2405e6, damping: 51078.7 }   # kg, N/m, N s/m
    y: { mass: 3283.6, stiffness: 1.2405e6, damping: 25539.4 }
root:
  - offset: [0.3048, 0, 0]
  - hinge: flap
  - hinge: lag
    damping: 6000.0         # N m s/rad, the lag damper
blade:
  axis:
    - { x: 0.0, y: 0.0, z: 0.0 }
    - { x: 7.3152, y: 0.0, z: 0.0 }
  sections:   # kg/m, kg m, N, N m^2: a metal blade's stiffness, uniform
    - { s: 0.0, I00: 12.97, I20: 0.02, I02: 0.002, EA: 1.0e9, EI_flap: 3.0e5,
        EI_lag: 6.0e6, GJ: 1.5e5 }
    - { s: 7.3152, I00: 12.97, I20: 0.02, I02: 0.002, EA: 1.0e9, EI_flap: 3.0e5,
        EI_lag: 6.0e6, GJ: 1.5e5 }
  mesh:
    elements: 20
