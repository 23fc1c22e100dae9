# Default scenario: a model-scale barge section (B = 3 m, T = 0.6 m) floating freely in sway,
# heave and roll in regular beam waves, carrying the reference tank (l = 1.73 m, fill 0.6 m,
# 56 % of the total mass is liquid). The sea acts through the outer flow (radiation and
# diffraction, transient Green function, mean_position memory) plus hydrostatics and
# Froude–Krylov on the body-exact wetted surface; the tank through its wall pressures
# (fully nonlinear sloshing); ISITIMFB-equivalent mode decomposition couples them.
# Shared by the offline runner (`vessel_sim run config/default.yaml`) and the ROS node
# (loaded into the node's private namespace). SI units, radians, earth frame E (docs/notation.md).
# Every key: meaning [unit] (allowed range). Unknown keys are rejected.
# Other scenarios: config/prescribed_tank.yaml (tank only, prescribed sway),
# config/two_side_tanks.yaml, config/lng_full_scale.yaml.

gravity: 9.80665            # gravitational acceleration [m/s^2] ([1, 30])

simulation:
  duration: 60.0            # length of an offline run [s] ((0, 1e6]); the node runs until stopped
  time_step: 0.05           # solver and outer-flow time step [s] ((0, 1]); T/36 at the wave period

output:
  wave_probes_y: [0.0, 1.5]  # earth-frame y of incident-wave gauges [m] (|y| <= 1e4, at most 64)
  interval: 0.05            # time between output rows [s] ([time_step, 1e4])

body:
  motion: free              # free | prescribed (prescribed: see config/prescribed_tank.yaml)
  initial: {sway: 0.0, heave: 0.0, roll: 0.0}   # initial offsets [m, m, rad] (free decay)
  hull:                     # {type: box, ...} or {type: offsets, points: [[y, z], ...]}
    type: box
    breadth: 3.0            # B [m] ((0, 500])
    draught: 0.6            # calm draught T [m] ((0, depth))
    depth: 1.2              # keel to deck D [m] ((0, 500])
    bilge_radius: 0.0       # [m] ([0, min(B/2, D)])
  mass: 807.0               # dry mass per unit length [kg/m] ((0, 1e8]); dry + liquid must equal
                            # the displaced mass rho B T = 1845 kg/m (checked, 0.5 %)
  cog: [0.0, -0.1]          # dry centre of gravity in the body frame [m] (z = 0: calm waterline)
  roll_inertia: 890.0       # dry roll inertia about the CoG [kg m^2/m] ((0, 1e12])
  damping: {roll_linear: 0.0, roll_quadratic: 0.0}   # viscous roll damping [N m s/m], [N m s^2/m]

mooring:                    # linear springs/dampers at the body origin ([0, 1e12] each)
  sway_stiffness: 500.0     # [N/m per m]: sway period ~ 15 s, well below the wave frequency
  sway_damping: 200.0       # [N s/m per m]

control:
  constant_wrench: {fy: 0.0, fz: 0.0, mx: 0.0}   # steady external load [N/m, N/m, N m/m]

coupling:
  method: mode_decomposition   # mode_decomposition | isitimfb (iterated, Aitken-relaxed)
  tolerance: 1.0e-10           # ISITIMFB |da| <= tol (|a| + g) ((0, 1e-2])
  max_iterations: 100          # ISITIMFB cap ([1, 10000])
  cross_check: false           # also solve by the other method and report the difference

outer_flow:
  enabled: true             # false: tank-only run (no hull loads)
  memory: mean_position     # mean_position | exact (offline: ~0.05-0.7 s per step, docs/outer_flow.md §8)
  # memory_length: kept memory [s] ([time_step, 1e5]); unset: 70 sqrt(B_wp/g) (38.7 s here),
  # the 1/t tail beyond is exact and memory_window (bohman | none) tapers the rest passively
  # (docs/outer_flow.md §4.1)
  # max_panel_length: each contour side in ceil(length / this) panels [m] ((0, 1e3]; the
  # longest is up to 1 + c (pi/2 - 1) times it at panel_clustering c); unset: the upright wetted
  # contour over 40 (0.105 m here), within 1 % of a converged run (docs/outer_flow.md §10)
  # hull_elements: quadratic_bspline | constant; unset: B-splines (constant panels with
  # second_order_loads). panel_clustering: 0 uniform .. 1 cosine towards corners and waterline
  # ([0, 1]); unset: 1 with B-splines, 0.5 with constant panels. max_panel_turn: the largest
  # turning of a curved contour across one panel [rad] ([0, 0.3]; unset 0.175)
  density: 1025.0           # sea water [kg/m^3] ([1, 20000])
  irregular_frequency_removal: extended_lid   # extended_lid | none (docs/outer_flow.md §5.4)

tanks:
  - name: tank1             # unique name, used in output columns
    position: [0.0, -0.5]   # body-frame position of the tank's bottom centre [m]
    breadth: 1.73           # inner breadth [m] ((0, 200])
    height: 1.0             # inner height [m] ((0, 200])
    fill_depth: 0.6         # calm liquid depth [m] (the free surface must meet the side walls)
    liquid_density: 1000.0  # [kg/m^3] ([1, 20000])
    dissipation: {damping_ratio: 0.01}   # {mu: [s/m]} or {damping_ratio: zeta_1 [-]} ([0, 0.2])
    probes_y: [0.0]         # wave gauges, tank-frame y from the centreline [m]
    numerics: {free_surface_nodes: 21}   # markers on the free surface ([9, 401])

waves:
  type: regular             # calm | regular | irregular
  direction: 1              # +1: waves travel towards +y (come from starboard), -1: towards -y
  ramp_time: 9.0            # half-cosine start-up and cross-fade time [s] ([0, 1e4])
  # regular (type: regular)
  height: 0.04              # crest-to-trough height H [m] ((0, 30], H/lambda <= 1/7)
  period: 1.8               # wave period T [s] ((0, 60])
  phase: 0.0                # phase at t = 0, y = 0 [rad] (finite)
  # irregular (type: irregular)
  spectrum: jonswap         # jonswap | pierson_moskowitz | bretschneider | table
  hs: 0.04                  # significant wave height Hm0 [m] ((0, 30], Hs/lambda_p <= 1/7)
  tp: 1.8                   # peak period [s] ((0, 30]; pierson_moskowitz derives it from hs)
  gamma: 3.3                # JONSWAP peak enhancement [-] ([1, 10])
  sigma_a: 0.07             # JONSWAP spectral width below the peak [-] ((0, 0.5])
  sigma_b: 0.09             # JONSWAP spectral width above the peak [-] ((0, 0.5])
  # table: [[omega, S], ...]  # user spectrum rows [rad/s, m^2 s/rad] (spectrum: table)
  components: 200           # number of wave components N [-] ([20, 5000])
  seed: 1                   # random-phase seed (>= 0); same seed -> bit-identical sea
  omega_min_factor: 0.5     # synthesis band lower edge / omega_p [-] ((0, 0.999])
  omega_max_factor: 4.0     # synthesis band upper edge / omega_p [-] ((1.001, 20])
  jitter: 0.5               # random frequency shift as a fraction of the bin width [-] ([0, 0.99])
