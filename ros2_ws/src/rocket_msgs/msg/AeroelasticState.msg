# Aeroelastic state at t_k, published by the aero node (rocket_aero.aeroelastic).
# Beam bending in the pitch (x-z) and yaw (x-y) planes; the elastic deflections are measured
# from the rigid body (free-free modes, mass-orthogonal to the rigid-body motion).
std_msgs/Header header            # stamp = t_k, frame_id = "base_link_frd"
uint64 step
string coupling                   # none | one_way | two_way (structure.coupling)
float64[] frequencies_hz          # instantaneous elastic frequencies (the same in both planes)
float64[] modal_pitch             # modal coordinates of the mass-normalised modes [m kg^0.5]
float64[] modal_pitch_rate
float64[] modal_yaw
float64[] modal_yaw_rate
float64[3] nose_tip_deflection_body_frd_m   # (0, v, w) of the nose tip
float64 nose_tip_deflection_m     # magnitude
# Load increments of the deformed shape (fed to the flight unless coupling = none)
float64 delta_cn
float64 delta_cm
float64 delta_cy
float64 delta_cn_yaw
float64[3] delta_force_body_frd_n
float64[3] delta_moment_body_frd_nm   # about the CG
