# The spin-up maneuver of Kane, Ryan and Banerjee (1987, J. Guidance 10(2), 139-151): a
# uniform cantilever beam on a hub that spins up by the smooth ramp law to 6 rad/s in 15 s,
# then holds the speed. Beam: L = 10 m, A = 4e-4 m^2, I = 2e-7 m^4, E = 7e10 Pa, rho = 3000
# kg/m^3 (rho A = 1.2 kg/m, EI = 1.4e4 N m^2). With the geometric stiffness the in-plane tip
# deflection stays small and settles; without it (model.geometric_stiffness: false, the
# "linear" floating-frame model) it diverges, since 6 rad/s is above the beam's first bending
# frequency at rest (3.8 rad/s).
# Run: rotorbeam simulate cases/spin_up.yaml --from undeformed --t-end 20 --dt 0.01
name: spin-up
rotor:
  omega: 6.0
  omega_profile: { type: smooth_ramp, omega: 6.0, duration: 15.0 }
blade:
  axis:
    - { x: 0.0, y: 0.0, z: 0.0 }
    - { x: 10.0, y: 0.0, z: 0.0 }
  sections:
    - { s: 0.0, I00: 1.2, I20: 1.0e-5, I02: 1.0e-5, EA: 2.8e7, EI_flap: 1.4e4, EI_lag: 1.4e4,
        GJ: 1.0e4 }
    - { s: 10.0, I00: 1.2, I20: 1.0e-5, I02: 1.0e-5, EA: 2.8e7, EI_flap: 1.4e4, EI_lag: 1.4e4,
        GJ: 1.0e4 }
  mesh:
    elements: 10
