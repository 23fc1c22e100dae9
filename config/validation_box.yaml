# Validation scenario (scripts/validate, docs/validation.md): a box section B = 2 m, T = 1 m
# (B/T = 2, the classical Vugts / Lewis-form test case) with no tank, floating freely in
# regular beam waves of small steepness. G at the centre of buoyancy (GM = B^2/12T = 0.333 m),
# roll radius of gyration B/4 about G, a soft sway mooring that keeps the mean position (sway
# period ~ 10 s, far below the waves). Keys in docs/configuration.md.
gravity: 9.80665
simulation: {duration: 48.0, time_step: 0.05}
output: {wave_probes_y: [0.0], interval: 0.05}

body:
  motion: free
  hull: {type: box, breadth: 2.0, draught: 1.0, depth: 2.0}
  mass: 2050.0              # = rho B T
  cog: [0.0, -0.5]
  roll_inertia: 512.5       # m (B/4)^2
  damping: {roll_linear: 0.0, roll_quadratic: 0.0}

mooring: {sway_stiffness: 2000.0, sway_damping: 2000.0}
coupling: {method: mode_decomposition}
outer_flow: {enabled: true, memory: mean_position, max_panel_length: 0.1,
             density: 1025.0}
tanks: []

waves:
  type: regular
  direction: 1
  ramp_time: 6.0
  height: 0.01
  period: 2.6
  phase: 0.0
