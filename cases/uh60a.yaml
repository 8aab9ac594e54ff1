# UH-60A main-rotor blade: the Yeo property set of a DYMORE model
# (uh60a/yeo_sections.csv, written by uh60a/make_sections.py from uh60a/source/), the
# built-in twist, and the quarter-chord line with its swept tip (beyond 0.93 R, 20 deg aft)
# as the bent reference axis. R = 8.1787 m, nominal speed 27.0 rad/s, 4 blades.
#
# Root chain: the elastomeric bearing as a coincident flap-lag-pitch hinge point at 0.381 m
# (UH-60A hinge offset), then the spindle and cuff to the beam root at 0.81787 m, rigid.
# The Yeo set starts at the beam root; the cuff's mass is in the Davis (1981) step-wise mass
# table (mass.dat): 47.92 kg/m from r = 0.3855 to 0.8255 m, 21.08 kg (with
# it the two sets agree: Davis outboard of 0.8255 m is 94.3 kg, the Yeo beam 95.9 kg). It is
# the rigid body below: mass 21.0848 kg, c.g. at the segment's middle (0.2245 m outboard of
# the hinge), inertia about the c.g. m L^2/12 = 0.3401 kg m^2 (L = 0.44 m) about the flap and
# lag axes and 0.0103 kg m^2 in feathering (Davis' torsional_inertia.dat integrated over the
# segment). Left out: Davis' 3.48 kg lump at r = 0.383..0.386 m (2-5 mm outboard of the
# hinge: no moment of inertia about the flap and lag hinges to speak of; cg.dat gives it one
# chordwise c.g. point of 184 mm of undocumented sign, which would add 0.12 kg m^2 of
# feathering inertia if taken), and the cuff's elasticity (Davis: GJ 2.87e5 N m^2 over
# 0.44 m, a 6.6e5 N m/rad torsion spring in series with the pitch link, i.e. within the
# pitch-link surrogate's uncertainty; EI 3.7e5 N m^2, ~100 times the blade's bending
# stiffness per length). Surrogates where the data has none:
#  - lag damper: linear, 5.0e3 N m s/rad (a damping surrogate: it sets the lag hinge mode's
#    damping ratio; it also stiffens the hinge at the second lag mode's frequency, which moves
#    that mode by several per cent: docs/verification.md, sensitivity to the surrogates);
#  - pitch link and swashplate: a torsion spring of 1.0e5 N m/rad on the pitch hinge;
#  - no flap or lag spring (an articulated hub). The fan plot's lag hinge branch implies a
#    lag restraint of about 6e3 N m/rad, for which no source gives a number; the one
#    published UH-60A lag spring found, GenHel's 15060 ft lbf/rad = 2.04e4 N m/rad (Howlett,
#    NASA CR-166309, 1981, as the J-GenHel reimplementation's H60_constants.jl has it), puts
#    the branch 5-16% above the published one from 50% to 100% speed, so it is not used
#    (docs/verification.md; validation/uh60a_test.cc).
# Gravity is left out: the studies are in vacuo.
name: uh60a
rotor:
  omega: 27.0
  blades: 4
root:
  - offset: [0.381, 0, 0]
  - hinge: flap
  - hinge: lag
    damping: 5.0e3
  - hinge: pitch
    stiffness: 1.0e5
  - rigid_body: { mass: 21.0848, cg: [0.2245, 0, 0],
                  inertia: [[0.0103, 0, 0], [0, 0.3401, 0], [0, 0, 0.3401]] }
  - offset: [0.43687, 0, 0]
blade:
  axis:   # the quarter-chord line, x from the beam root (r - 0.81787 m); twist from twist.dat
    - { x: 0.00000, y: 0.00000, z: 0.0, twist_deg: 9.8035 }
    - { x: 0.40213, y: 0.00000, z: 0.0, twist_deg: 9.8035 }
    - { x: 0.86557, y: 0.00000, z: 0.0, twist_deg: 9.8230 }
    - { x: 5.23453, y: 0.00000, z: 0.0, twist_deg: 0.2548 }
    - { x: 6.37439, y: 0.00000, z: 0.0, twist_deg: -1.2799 }
    - { x: 6.39275, y: 0.00000, z: 0.0, twist_deg: -2.5648 }
    - { x: 6.74380, y: 0.00000, z: 0.0, twist_deg: -3.5369 }
    - { x: 6.78767, y: 0.00000, z: 0.0, twist_deg: -3.5382 }
    - { x: 7.05335, y: -0.09087, z: 0.0, twist_deg: -3.5464 }
    - { x: 7.36083, y: -0.19603, z: 0.0, twist_deg: -2.4746 }
  sections_file: uh60a/yeo_sections.csv
  mesh:
    elements: 30
