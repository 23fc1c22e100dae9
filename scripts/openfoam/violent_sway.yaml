# Violent forced sloshing for the OpenFOAM interFoam comparison (scripts/openfoam_compare,
# docs/openfoam_comparison.md): the reference tank (l = 1.73 m, H = 1.0 m, h = 0.6 m, so the
# roof is 0.4 m above the calm surface) swayed y(t) = A cos(2 pi t / T + phase) with
# A = 0.05 m (2.9 % of the breadth) at T = 1.5 s, just below the first natural period
# T1 = 2 pi / sqrt(g k tanh(k h)) = 1.668 s (k = pi / l); phase -pi/2 (y = A sin(2 pi t / T):
# displacement, velocity and acceleration start from 0 under the ramp); half-cosine ramp over
# two periods; 20 s. The wall run-up reaches the roof every period. Same structure as
# config/prescribed_tank.yaml. scripts/openfoam_compare reads the case from this file and
# passes its --amplitude / --period / --ramp-time / --duration options to both solvers
# (vessel_sim through --set). SI units, radians, earth frame E.

gravity: 9.80665            # gravitational acceleration [m/s^2]

simulation:
  duration: 20.0            # length of the run [s]
  time_step: 0.025          # solver time step [s] (T/60)

output:
  wave_probes_y: [0.0]      # earth-frame y of incident-wave gauges [m] (calm sea: all zero)
  interval: 0.025           # time between output rows [s]

body:
  motion: prescribed        # the tank's motion is given; the liquid responds
  prescribed:               # x(t) = sum amplitude cos(2 pi t / period + phase)
    sway: [{amplitude: 0.05, period: 1.5, phase: -1.5707963267948966}]   # [m], [s], [rad]
    heave: []
    roll: []
    ramp_time: 3.0          # half-cosine start-up r(t) = (1 - cos(pi t / ramp_time)) / 2 [s]
  mass: 2000.0              # dry mass per unit length [kg/m] (unused: prescribed motion)
  cog: [0.0, 0.0]           # centre of gravity in the body frame [m]
  roll_inertia: 500.0       # roll inertia about the CoG [kg m^2/m] (unused)

tanks:
  - name: tank1             # output columns tank.tank1.*, force.tank.tank1.*
    position: [0.0, -0.3]   # body-frame position of the tank's bottom centre [m]
    breadth: 1.73           # inner breadth [m]
    height: 1.0             # inner height [m]
    fill_depth: 0.6         # calm liquid depth [m]
    liquid_density: 1000.0  # [kg/m^3]
    dissipation: {damping_ratio: 0.0}   # no porous-wall damping: interFoam has none either
    probes_y: [-0.859, 0.0, 0.859]      # gauges at the interFoam wall-column centres and the centre [m]
    numerics: {free_surface_nodes: 33}  # markers on the free surface

waves:
  type: calm                # no incident sea: the tank alone
