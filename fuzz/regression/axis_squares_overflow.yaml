# Finding: the reader summed the axis length with stableNorm (finite, 1e200), the model
# builder with norm (the square overflows: inf, then NaN arc lengths, which tripped the
# assertion in SectionTable::At). The reader now uses norm too and refuses it.
rotor: {omega: 10.0}
blade:
  axis: [{x: 0, y: 0, z: 0}, {x: 1.0e200, y: 0, z: 0}]
  sections:
    - {s: 0, I00: 1.0, EA: 1.0e8, EI_flap: 1.0e5, EI_lag: 1.0e6, GJ: 1.0e4}
    - {s: 1.0e200, I00: 1.0, EA: 1.0e8, EI_flap: 1.0e5, EI_lag: 1.0e6, GJ: 1.0e4}
  mesh: {elements: 4}
