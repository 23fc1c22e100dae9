# Default scenario: a model-scale sea for the tank l = 1.73 m (the project's reference case).
# Shared by the offline runner (`vessel_sim run config/default.yaml`) and the ROS node
# (loaded into the node's private namespace). SI units, radians, earth frame E (docs/notation.md).
# Every key: meaning [unit] (allowed range). Unknown keys are rejected.

gravity: 9.80665            # gravitational acceleration [m/s^2] ([1, 30])

simulation:
  duration: 600.0           # length of an offline run [s] ((0, 1e6]); the node runs until stopped
  time_step: 0.02           # solver time step [s] ((0, 1])

output:
  wave_probes_y: [0.0, 0.865]  # earth-frame y of incident-wave gauges [m] (|y| <= 1e4, at most 64)

waves:
  type: irregular           # calm | regular | irregular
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
