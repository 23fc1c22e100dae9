# Active anti-roll tank controller (nodes/anti_roll_tank_controller.py): a reversible pump
# between two side tanks. Moving V [m^2/m] from tank_neg (at -y) into tank_pos (at +y) puts
# M_x = -a V on the section, a = rho_l g (y_pos - y_neg) (18640 N m/m per m^2/m for
# config/two_side_tanks.yaml). The controller servoes V to V_ref = (kp alpha + kd alpha_dot)/a,
# the volume whose moment is -(kp alpha + kd alpha_dot), relative to V when it was enabled:
#   q = (V_ref - V) / volume_time_constant + feedforward dV_ref/dt,  |q| <= max_flow,
# +q into tank_pos, -q into tank_neg (~tank/<name>/pump_flow), both stopped near a tank limit.
# Private parameters of the node; a bad or unknown key stops it at start (exit 2), naming each.
# Per metre of section length, SI units, radians. docs/controllers.md has the tuning and figures.

sim_ns: /vessel_sim       # namespace of the simulator node (~imu, ~tank/<name>/..., tanks[])
enabled: true             # start switched on; ~enable (std_srvs/SetBool) switches at run time
start_time: 0.0           # stay idle until this simulation time [s] ([0, 1e6]); again after
                          # every simulator ~reset (a demo shows the uncontrolled motion first)
tank_neg: port            # tank at -y (a tanks[].name of the scenario)
tank_pos: starboard       # tank at +y (a tanks[].name, at larger body y than tank_neg)
kp: 0.0                   # roll-angle gain of the requested moment [N m/m per rad] ([0, 1e8])
kd: 3000.0                # roll-rate gain of the requested moment [N m s/m per rad] ([0, 1e8]);
                          # two_side_tanks: critical roll damping 2 sqrt(C44 I44) ~ 1.5e4
                          # (C44 ~ 19400, roll period 2.43 s), own zeta ~ 0.04: 3000 adds 0.2
max_volume: 0.05          # |V_ref| limit [m^2/m] ((0, 1e4]): 0.05 = 6 cm of level in a 0.8 m
                          # tank (fill 0.3 m), up to a x 0.05 = 930 N m/m
max_flow: 0.05            # pump flow limit |q| [m^2/s per m] ((0, 1e3]): 6 cm/s of level in a
                          # 0.8 m tank
volume_time_constant: 0.15 # volume servo time constant [s] ((0, 100], >= 2 / rate)
feedforward: 1.0          # weight of dV_ref/dt (from successive IMU samples) in q [-] ([0, 2])
limit_margin: 0.05        # stop a transfer that would bring a tank within this fraction of its
                          # side-wall height of the wall top / bottom [-] ((0.02, 0.45]; the
                          # simulator refuses at 0.02)
rate: 20.0                # control rate [Hz] of ROS time (simulation time) ([1, 1000])
imu_timeout: 0.5          # no IMU sample for this long [s] ((0, 1e4]): pumps stopped, warned
