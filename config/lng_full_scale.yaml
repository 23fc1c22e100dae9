# Full-scale LNG-carrier midship section (B = 46 m, T = 11 m, bilge radius 2.5 m) with two
# side-by-side membrane tanks (20 m wide, 26 m high, chamfered, 30 % filled with LNG) in a
# JONSWAP beam sea (Hs = 4 m, Tp = 10 s). Keys in docs/configuration.md.
# The mean hull's first irregular frequencies (heave ~1.0, sway ~1.25 rad/s) lie in the wave
# band; the default outer_flow.irregular_frequency_removal: extended_lid damps them (docs/
# outer_flow.md §5.4; higher interior modes, e.g. sway m = 4 near 1.7 rad/s, decay slowly).

gravity: 9.80665
simulation: {duration: 1800.0, time_step: 0.2}
output: {wave_probes_y: [0.0], interval: 0.5}   # rows every 0.5 s (each row costs one extra stage)

body:
  motion: free
  hull: {type: box, breadth: 46.0, draught: 11.0, depth: 29.0, bilge_radius: 2.5}
  mass: 377716.4            # dry [kg/m]; + 138180 kg/m of LNG = rho x displaced area (checked)
  cog: [0.0, 2.0]           # dry CoG 13 m above the keel
  roll_inertia: 9.7e7       # dry, radius of gyration ~ 0.35 B
  damping: {roll_linear: 0.0, roll_quadratic: 2.0e9}   # bilge-keel-like quadratic damping

mooring: {sway_stiffness: 2.0e4, sway_damping: 5.0e4}
coupling: {method: mode_decomposition}
# The outer flow's numerics are the hull-scaled defaults (`vessel_sim check` prints them) but for
# the panel length: the wetted contour over 30 quadratic B-spline spans instead of 40, each bilge
# refined to at most 10 degrees per span, 58 in all (60 unknowns; 40 give 70). Every a, b, |F|
# is within 0.74 % of a converged run with 30 (0.69 % with 40), with fewer unknowns for the
# memory sum (docs/outer_flow.md §10). Memory 70 sqrt(B_wp/g) in single precision.
outer_flow: {enabled: true, memory: mean_position, density: 1025.0, max_panel_length: 2.2}

tanks:
  - name: port
    position: [-11.5, -9.0]
    breadth: 20.0
    height: 26.0
    fill_depth: 7.8
    liquid_density: 470.0
    chamfers: {lower: {width: 3.0, height: 3.0}, upper: {width: 5.0, height: 5.0}}
    dissipation: {damping_ratio: 0.01}
    probes_y: [0.0]
    numerics: {free_surface_nodes: 21}
  - name: starboard
    position: [11.5, -9.0]
    breadth: 20.0
    height: 26.0
    fill_depth: 7.8
    liquid_density: 470.0
    chamfers: {lower: {width: 3.0, height: 3.0}, upper: {width: 5.0, height: 5.0}}
    dissipation: {damping_ratio: 0.01}
    probes_y: [0.0]
    numerics: {free_surface_nodes: 21}

waves:
  type: irregular
  direction: 1
  ramp_time: 60.0
  spectrum: jonswap
  hs: 4.0
  tp: 10.0
  gamma: 3.3
  components: 200
  seed: 1
  omega_min_factor: 0.5
  omega_max_factor: 3.0
