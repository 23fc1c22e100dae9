# Validation scenario (scripts/validate, docs/validation.md): the full-scale LNG-carrier
# midship section of config/lng_full_scale.yaml (B = 46 m, T = 11 m, bilge radius 2.5 m)
# without its tanks (dry mass = displacement), free in regular beam waves of small steepness,
# with the full-scale numerics (dt 0.2 s, 50 s memory, extended lid, single-precision memory).
# KG = 13 m (cog z = 2 m above the waterline), roll radius of gyration 0.35 B, a soft sway
# mooring. Keys in docs/configuration.md.
gravity: 9.80665
simulation: {duration: 1500.0, time_step: 0.2}
output: {wave_probes_y: [0.0], interval: 0.2}

body:
  motion: free
  hull: {type: box, breadth: 46.0, draught: 11.0, depth: 29.0, bilge_radius: 2.5}
  mass: 515900.0
  cog: [0.0, 2.0]
  roll_inertia: 1.3384e8    # m (0.35 B)^2
  damping: {roll_linear: 0.0, roll_quadratic: 0.0}

mooring: {sway_stiffness: 2.0e4, sway_damping: 2.0e5}
coupling: {method: mode_decomposition}
outer_flow: {enabled: true, memory: mean_position, max_panel_length: 1.7,
             density: 1025.0, memory_precision: single}
tanks: []

waves:
  type: regular
  direction: 1
  ramp_time: 40.0
  height: 0.1
  period: 10.0
  phase: 0.0
