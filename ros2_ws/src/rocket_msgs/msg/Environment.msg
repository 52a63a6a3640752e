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
float64[3] gust_body_mps          # discrete 1-cosine gust (eq. 9), air velocity in body FRD
float64[3] turbulence_body_mps    # von Karman turbulence u, v, w, air velocity in body FRD
float64[3] turbulence_rates_body_radps  # von Karman p, q, r (body FRD)
float64[3] turbulence_sigma_mps   # RMS intensities sigma_u, sigma_v, sigma_w in force at this step
float64[3] turbulence_length_m    # MIL-HDBK-1797 scale lengths L_u, L_v, L_w
