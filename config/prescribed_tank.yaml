# Tank-only scenario: the reference tank (l = 1.73 m, h = 0.6 m) on a section whose sway is
# prescribed at T = 1.3 s (no outer flow; the body motion is given, the liquid responds). The
# classical forced-sloshing set-up for checking the tank model and sweeping its response:
#   vessel_sim sweep config/prescribed_tank.yaml --param body.prescribed.sway.0.period ...
# SI units, radians, earth frame E (docs/notation.md). Every key: meaning [unit] (allowed range).
# Unknown keys are rejected. The full key reference is docs/configuration.md.

gravity: 9.80665            # gravitational acceleration [m/s^2] ([1, 30])

simulation:
  duration: 60.0            # length of an offline run [s] ((0, 1e6]); the node runs until stopped
  time_step: 0.05           # solver time step [s] ((0, 1]); T/26 at the wave period

output:
  wave_probes_y: [0.0, 0.865]  # earth-frame y of incident-wave gauges [m] (|y| <= 1e4, at most 64)
  interval: 0.05            # time between output rows [s] ([time_step, 1e4])

body:
  motion: prescribed        # free | prescribed
  prescribed:               # x(t) = sum amplitude cos(2 pi t / period + phase), SI units, rad
    sway: [{amplitude: -0.01, period: 1.3, phase: 0.0}]   # [m], [s], [rad]
    heave: []
    roll: []
    ramp_time: 2.6          # half-cosine start-up of the prescribed motion [s] ([0, 1e4])
  mass: 2000.0              # dry mass per unit length [kg/m] ((0, 1e8]) (free motion)
  cog: [0.0, 0.0]           # centre of gravity in the body frame [m]
  roll_inertia: 500.0       # roll inertia about the CoG [kg m^2/m] ((0, 1e12])

tanks:
  - name: tank1             # unique name, used in output columns
    position: [0.0, -0.3]   # body-frame position of the tank's bottom centre [m]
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
  ramp_time: 10.0           # half-cosine start-up and cross-fade time [s] ([0, 1e4])
  # regular (type: regular)
  height: 0.04              # crest-to-trough height H [m] ((0, 30], H/lambda <= 1/7)
  period: 1.3               # wave period T [s] ((0, 60])
  phase: 0.0                # phase at t = 0, y = 0 [rad] (finite)
  # irregular (type: irregular)
  spectrum: jonswap         # jonswap | pierson_moskowitz | bretschneider | table
  hs: 0.04                  # significant wave height Hm0 [m] ((0, 30], Hs/lambda_p <= 1/7)
  tp: 1.4                   # peak period [s] ((0, 30]; pierson_moskowitz derives it from hs)
  gamma: 3.3                # JONSWAP peak enhancement [-] ([1, 10])
  sigma_a: 0.07             # JONSWAP spectral width below the peak [-] ((0, 0.5])
  sigma_b: 0.09             # JONSWAP spectral width above the peak [-] ((0, 0.5])
  # table: [[omega, S], ...]  # user spectrum rows [rad/s, m^2 s/rad] (spectrum: table)
  components: 200           # number of wave components N [-] ([20, 5000])
  seed: 1                   # random-phase seed (>= 0); same seed -> bit-identical sea
  omega_min_factor: 0.5     # synthesis band lower edge / omega_p [-] ((0, 0.999])
  omega_max_factor: 4.0     # synthesis band upper edge / omega_p [-] ((1.001, 20])
  jitter: 0.5               # random frequency shift as a fraction of the bin width [-] ([0, 0.99])
