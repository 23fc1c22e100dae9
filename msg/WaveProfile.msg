# Incident wave elevation along the section (earth frame E, docs/method.md §2).
Header header            # stamp: ROS time of publication; frame_id: earth frame (world)
float64 sim_time         # [s] simulation time of the sample
float64[] y              # [m] earth-frame y of each sample point
float64[] eta            # [m] incident free-surface elevation above the calm level at y
