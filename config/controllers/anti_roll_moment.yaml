# Active anti-roll moment controller (nodes/anti_roll_moment_controller.py): fins or a gyro
# stabiliser modelled as a roll moment on the section, M_x = -(kp alpha + kd alpha_dot),
# limited in size and rate, sent as a body-axes WrenchStamped on <sim_ns>/control_wrench.
# Private parameters of the node; a bad or unknown key stops it at start (exit 2), naming each.
# Per metre of section length, SI units, radians. docs/controllers.md has the tuning and figures.

sim_ns: /vessel_sim       # namespace of the simulator node (its ~imu, ~control_wrench) (non-empty)
enabled: true             # start switched on; ~enable (std_srvs/SetBool) switches at run time
start_time: 0.0           # stay idle until this simulation time [s] ([0, 1e6]); again after
                          # every simulator ~reset (a demo shows the uncontrolled motion first)
kp: 0.0                   # roll-angle gain [N m/m per rad] ([0, 1e8]); adds roll stiffness
                          # (C44 of the default barge ~15800 N m/rad per m: kp = 1600 is +10 %)
kd: 1500.0                # roll-rate gain [N m s/m per rad] ([0, 1e8]); adds roll damping: the
                          # default barge's critical damping 2 sqrt(C44 I44) is ~1.2e4 N m s/rad
                          # (roll period 2.35 s), so 1500 adds zeta ~ 0.13 to its own ~0.015
max_moment: 500.0         # actuator saturation |M_x| [N m/m] ((0, 1e9]); ~3 % of the barge's
                          # C44 x 1 rad, i.e. it can hold ~1.8 deg of static heel
max_moment_rate: 5000.0   # actuator rate limit |dM_x/dt| [N m/m/s] ((0, 1e12]): full moment in
                          # 0.1 s, fast against the ~2.35 s roll period
rate: 20.0                # control rate [Hz] of ROS time (simulation time) ([1, 1000]); the IMU
                          # comes at the simulator's publish_rate (20 Hz)
imu_timeout: 0.5          # no IMU sample for this long [s] ((0, 1e4]): moment released, warned
frame_id: base_link       # header.frame_id of the wrench: base_link (or "") = body axes,
                          # world = earth axes (the same torque.x for a roll moment)
