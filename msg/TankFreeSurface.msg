# Free surface of one tank (its liquid markers, from the -y wall to the +y wall).
Header header            # stamp: ROS time of publication; frame_id: the body frame (~base_frame)
float64 sim_time         # [s] simulation time of the sample
float64[] y              # [m] body-frame y of each marker (tank frame + tank position)
float64[] z              # [m] body-frame z of each marker (z = 0: the calm waterline)
float64 eta_wall_neg     # [m] elevation above the calm fill level at the -y wall
float64 eta_wall_pos     # [m] elevation above the calm fill level at the +y wall
float64 pump_flow        # [m^2/s per m] ballast flow applied in the last step (+ fills; 0 at a
                         # full/empty limit or without a command on ~tank/<name>/pump_flow)
float64 pumped_volume    # [m^2/m] volume delivered by the pump since the start or ~reset
bool reduced_model       # true while the tank runs on its reduced (modal) model: its BEM could
                         # not continue (docs/tank_flow.md "Reduced model"; ~diagnostics says why)
