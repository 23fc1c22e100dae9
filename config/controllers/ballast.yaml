# Ballast (heel) controller (nodes/ballast_controller.py): levels a steady heel by pumping
# between two side tanks. PI on the low-pass-filtered roll alpha_f (two first-order lags):
#   q_u = kp (alpha_f - reference_roll) + I,  q = slew(sat(q_u)),  |I| <= max_flow,
#   dI/dt = ki (alpha_f - reference_roll), frozen while the pump cannot follow q_u in that
#   direction (saturated, slewing, stopped at a tank limit or refused): conditional integration
# q > 0 moves liquid from tank_neg (-y) into tank_pos (+y), which heels the section to -roll.
# Plant: dalpha/dt = -G q with G = rho_l g dy / C44 ~ 18640 / 19400 = 0.96 rad per m^2/m
# (config/two_side_tanks.yaml); kp = 0.4, ki = 0.04 put the poles of s^2 + G kp s + G ki at
# -0.19 +- 0.08i 1/s (zeta ~ 1, omega_n ~ 0.2 rad/s), far below the roll resonance (2.6 rad/s)
# that the filter keeps out of the loop (phase margin 33 deg, gain margin 11 dB with the
# filter and 0.1 s of delay).
# Private parameters of the node; a bad or unknown key stops it at start (exit 2), naming each.
# Per metre of section length, SI units, radians. docs/controllers.md has the tuning and figures.

sim_ns: /vessel_sim       # namespace of the simulator node (~imu, ~tank/<name>/..., tanks[])
enabled: true             # start switched on; ~enable (std_srvs/SetBool) switches at run time
start_time: 0.0           # stay idle until this simulation time [s] ([0, 1e6]); again after
                          # every simulator ~reset (a demo shows the uncontrolled motion first)
tank_neg: port            # tank at -y (a tanks[].name of the scenario)
tank_pos: starboard       # tank at +y (a tanks[].name, at larger body y than tank_neg)
reference_roll: 0.0       # heel to hold [rad] ([-0.5, 0.5])
kp: 0.4                   # proportional gain [m^2/s per m per rad] ([0, 1e3])
ki: 0.04                  # integral gain [m^2/s^2 per m per rad] ([0, 1e3])
filter_time_constant: 1.0 # each of the two roll low-pass lags [s] ([0, 1e3]; 0: unfiltered):
                          # wave roll at 1.8 s period passes at 8 %, 33 deg lag at 0.3 rad/s
max_flow: 0.01            # pump flow limit |q| [m^2/s per m] ((0, 1e3]): 1.25 cm/s of level in
                          # a 0.8 m tank
max_flow_rate: 0.01       # pump ramp limit |dq/dt| [m^2/s^2 per m] ((0, 1e6]): full flow in 1 s
limit_margin: 0.05        # stop a transfer that would bring a tank within this fraction of its
                          # side-wall height of the wall top / bottom [-] ((0.02, 0.45]; the
                          # simulator refuses at 0.02)
rate: 10.0                # control rate [Hz] of ROS time (simulation time) ([1, 1000])
imu_timeout: 0.5          # no IMU sample for this long [s] ((0, 1e4]): pumps stopped, warned
