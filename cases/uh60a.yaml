# UH-60A main-rotor blade (issue 5, first increment): the Yeo property set of a DYMORE model
# (uh60a/yeo_sections.csv, written by uh60a/make_sections.py from uh60a/source/), the
# built-in twist, and the quarter-chord line with its swept tip (beyond 0.93 R, 20 deg aft)
# as the bent reference axis. R = 8.1787 m, nominal speed 27.0 rad/s, 4 blades.
#
# Root chain: the elastomeric bearing as a coincident flap-lag-pitch hinge point at 0.381 m
# (UH-60A hinge offset), then the spindle and cuff to the beam root at 0.81787 m (rigid; its
# mass is not in the data and is left out). Surrogates where the data has none:
#  - lag damper: linear, 5.0e3 N m s/rad (a damping surrogate: it sets the lag mode's damping
#    ratio, not its frequency);
#  - pitch link and swashplate: a torsion spring of 1.0e5 N m/rad on the pitch hinge;
#  - no flap or lag spring (an articulated hub).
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
