# An axis whose length is finite with stableNorm (1e200) but overflows with norm (the square
# is inf, then the arc lengths NaN, which would trip the assertion in SectionTable::At). The
# reader and the model builder both use norm; the reader refuses it.
rotor: {omega: 10.0}
blade:
  axis: [{x: 0, y: 0, z: 0}, {x: 1.0e200, y: 0, z: 0}]
  sections:
    - {s: 0, I00: 1.0, EA: 1.0e8, EI_flap: 1.0e5, EI_lag: 1.0e6, GJ: 1.0e4}
    - {s: 1.0e200, I00: 1.0, EA: 1.0e8, EI_flap: 1.0e5, EI_lag: 1.0e6, GJ: 1.0e4}
  mesh: {elements: 4}
