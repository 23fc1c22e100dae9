# A free-floating 0.3 m box section in regular beam seas, no mooring: the wave drift force
# carries it down-wave (about 0.2 m in 40 s, docs/outer_flow.md §12). Its heave must not depend
# on where it has drifted to (§11): `scripts/drift_check` runs it with the calm surface following
# the slow sway (the default) and held at the start position.
gravity: 9.80665
simulation:
  duration: 40.0            # 52 wave periods
  time_step: 0.0192         # T/40
output:
  wave_probes_y: [0.0]
  interval: 0.0192
body:
  motion: free
  initial: {sway: 0.0, heave: 0.0, roll: 0.0}
  hull: {type: box, breadth: 0.3, draught: 0.1, depth: 0.2, bilge_radius: 0.0}
  mass: 30.75               # rho B T: floats at its draught
  cog: [0.0, -0.03]         # KG 0.07 m
  roll_inertia: 0.3075      # radius of gyration 0.10 m
mooring: {sway_stiffness: 0.0, sway_damping: 0.0}   # none: it drifts
outer_flow:
  enabled: true
  memory: mean_position
  max_panel_length: 0.01    # 50 panels
  second_order_loads: true  # the wave drift force (docs/outer_flow.md §12)
tanks: []
waves:
  type: regular
  direction: 1
  ramp_time: 3.0
  height: 0.004             # A = 2 mm
  period: 0.769             # omega sqrt(B/2g) = 1.01
  phase: 0.0
