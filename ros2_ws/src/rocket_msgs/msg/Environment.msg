# Atmosphere and wind at the vehicle at t_k, published by the environment node.
std_msgs/Header header            # stamp = t_k, frame_id = "ned"
uint64 step
float64 temperature_k
float64 pressure_pa
float64 density_kgpm3
float64 speed_of_sound_mps
float64 dynamic_viscosity_pas
float64 geopotential_altitude_m
float64[3] wind_ned_mps           # mean wind velocity (where the air goes), local NED
