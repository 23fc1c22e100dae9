# Parameters of the ROS node only (the scenario itself is config/default.yaml).
real_time_factor: 1.0       # simulated seconds per wall-clock second [-] ([0.01, 1000])
publish_clock: false        # true: publish /clock (simulation time), stamp everything with the
                            # simulation time and publish states per simulated second; the launch
                            # files set it together with /use_sim_time (sim.launch sim_time:=true)
publish_rate: 20.0          # rate of ~pose, ~twist, ~imu, tf, ~tank/<name>/free_surface, ~wave_profile
                            # [Hz] ([0.1, 1000]; per simulated second with publish_clock, else wall)
loads_rate: 2.0             # rate of ~loads [Hz] ([0, 100]; 0: off); each costs one extra solver stage
markers_rate: 10.0          # rate of ~markers (rviz MarkerArray) [Hz] ([0, 100]; 0: off)
markers:
  extrusion: 0.0            # length of the section drawn along x [m] ([0, 1e4]; 0: the hull breadth)
  load_scale: 0.0           # load arrows: length per N/m [m/(N/m)] ([0, 1e3]; 0: no arrows; each
                            # frame with arrows costs one extra solver stage)
control_wrench_timeout: 0.5 # ~control_wrench returns to zero after this long without a message
                            # [simulated s] ([0, 1e4]; 0: held until the next message)
world_frame: world          # earth frame id (REP-103 ENU; the section plane is y-z)
base_frame: base_link       # body frame id: tf world_frame -> base_frame, frame of the tank free surfaces (non-empty)
imu:
  frame_id: imu_link        # frame of ~imu, fixed to base_frame (on /tf_static), axes parallel to it
  position: [0.0, 0.0]      # [y, z] of the IMU in base_frame [m] (|.| <= 1e4); z = 0 is the calm waterline
wave_profile:
  y_min: -5.0               # first sample of ~wave_profile and of the rviz sea, earth y [m]
  y_max: 5.0                # last sample, earth y [m] (> y_min)
  points: 101               # number of samples [-] ([2, 10000])
