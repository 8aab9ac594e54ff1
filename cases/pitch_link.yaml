# The articulated rotor of articulated_rotor.yaml with its root as built: the pitch hinge held
# by a pitch link from the swashplate to a pitch horn (delta-3 = 30 degrees), the lag hinge by
# an elastomer (its spring) and a hydraulic lag damper with blow-off, instead of springs and a
# linear damper on the hinges.
#
# The horn point is a = 0.15 m ahead of the pitch axis and x_h = 0.0866 m outboard of the flap
# hinge (0.0634 m inboard of the pitch hinge): tan(delta_3) = x_h / a = 0.577, so the link
# takes 0.577 degrees of pitch off for each degree of flap up. The link (2.667e6 N/m at the
# 0.15 m arm) stands for the pitch spring of 6e4 N m/rad; the swashplate point sits 0.3 m below
# the horn, and the link's free length puts the collective at 8 degrees:
# 0.3 + 0.15 sin(8 deg) = 0.32088 m.
# The damper runs along x from the hub to a point of the lag hinge's frame 0.1 m behind it
# (y = -0.1 m): its rate is 0.1 m per radian of lag, so 4e5 N s/m is the 4e3 N m s/rad of
# articulated_rotor.yaml until it blows off at 0.05 m/s (20 kN).
# Try: rotorbeam equilibrium cases/pitch_link.yaml
#      rotorbeam modes cases/pitch_link.yaml
name: pitch-link-rotor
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
    stiffness: 4.0e4        # N m/rad, the elastomer
    name: cuff
  - offset: [0.15, 0, 0]
  - rigid_body: { mass: 4.0, cg: [0.05, 0, 0], inertia: [[0.01, 0, 0], [0, 0.02, 0], [0, 0, 0.02]] }
  - hinge: pitch
    name: horn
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
    - { s: 6.0, force: [0, 0, 100.0], time: { type: step, start: 5.0 } }
  mesh:
    elements: 16
force_elements:
  - name: pitch_link
    type: spring_damper
    from: { body: hub, point: [0.3866, 0.15, -0.3] }   # the swashplate, turning with the rotor
    to: { body: horn, point: [-0.0634, 0.15, 0.0] }    # the horn
    stiffness: 2.667e6      # N/m
    free_length: 0.32088    # m
  - name: lag_damper
    type: spring_damper
    from: { body: hub, point: [0.2, -0.1, 0] }
    to: { body: cuff, point: [0.1, -0.1, 0] }
    damping_table:          # [m/s, N]: 4e5 N s/m, blowing off above 0.05 m/s
      - [-0.5, -38000]
      - [-0.05, -20000]
      - [0.05, 20000]
      - [0.5, 38000]
model:
  structural_damping: { type: stiffness_proportional, beta: 1.0e-4 }
