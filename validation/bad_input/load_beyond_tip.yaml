# Bad input: a load beyond the tip.
# A 4-bladed articulated rotor of the kind of the paper's section 3.2: a 6 m blade with -8 deg
# linear twist on a flap-lag hinge sequence at 0.3 m (a surrogate flap spring, a lag spring
# with a viscous lag damper), then a pitch hinge whose spring stands for the pitch link and
# swashplate, the pitch bearing housing as a rigid body, 8 deg collective, gravity. The rotor
# spins up to 28 rad/s in 4 s for `simulate`; the blade is loaded by a step tip force at 5 s.
# Try: rotorbeam modes cases/articulated_rotor.yaml
#      rotorbeam simulate cases/articulated_rotor.yaml --from undeformed --t-end 6 --dt 0.005
name: articulated-rotor
rotor:
  omega: 28.0
  blades: 4
  gravity: [0, 0, -9.81]
  omega_profile: { type: smooth_ramp, omega: 28.0, duration: 4.0 }
root:
  - offset: [0.3, 0, 0]
  - hinge: flap
    stiffness: 2.0e3        # N m/rad, surrogate of the bearing's flap stiffness
  - hinge: lag
    stiffness: 4.0e4        # N m/rad
    damping: 4.0e3          # N m s/rad, the lag damper (linear surrogate)
  - offset: [0.15, 0, 0]
  - rigid_body: { mass: 4.0, cg: [0.05, 0, 0], inertia: [[0.01, 0, 0], [0, 0.02, 0], [0, 0, 0.02]] }
  - hinge: pitch
    stiffness: 6.0e4        # N m/rad, pitch link and swashplate
    neutral_deg: 8.0        # the collective
blade:
  axis:
    - { x: 0.0, y: 0.0, z: 0.0, twist_deg: 4.0 }
    - { x: 6.0, y: 0.0, z: 0.0, twist_deg: -4.0 }
  sections:
    - { s: 0.0, I00: 12.0, I10: 0.02, I20: 0.30, I02: 0.012, EA: 5.0e8, EI_flap: 2.5e5,
        EI_lag: 5.0e6, GJ: 1.8e5, shear_center: [-0.01, 0.0], EA_polar: 1.2e6 }
    - { s: 6.0, I00: 9.0, I10: 0.02, I20: 0.22, I02: 0.009, EA: 4.0e8, EI_flap: 1.5e5,
        EI_lag: 3.5e6, GJ: 1.2e5, shear_center: [-0.01, 0.0], EA_polar: 0.9e6 }
  loads:
    - { s: 7.0, force: [0, 0, 100.0], time: { type: step, start: 5.0 } }
  mesh:
    elements: 16
model:
  structural_damping: { type: stiffness_proportional, beta: 1.0e-4 }
