# Aerodynamic loads at t_k about the centre of gravity, published by the aero node.
# The coefficient set lets the dynamics node re-evaluate the loads at every RK4 stage
# of the exchange step (rocket_core.loadmodel.evaluate_aero).
std_msgs/Header header            # stamp = t_k, frame_id = "base_link_frd"
uint64 step
float64[3] force_body_frd_n
float64[3] moment_body_frd_nm     # about the CG
float64 mach
float64 alpha_rad                 # angle of attack, atan2(w, u) of the air-relative velocity
float64 beta_rad                  # sideslip, asin(v / V)
float64 airspeed_mps
float64 dynamic_pressure_pa
float64 reference_area_m2
float64 reference_length_m
# Static coefficients at (mach, alpha, beta, mass) and their local incidence slopes [1/rad]
float64 ca
float64 cn
float64 cy
float64 cm
float64 cn_yaw                    # yawing-moment coefficient (Cn)
float64 cl_roll                   # rolling-moment coefficient (Cl), fin cant forcing
float64 dca_dalpha
float64 dca_dbeta
float64 dcn_dalpha
float64 dcm_dalpha
float64 dcy_dbeta
float64 dcn_yaw_dbeta
# Damping derivatives, per unit of (rate * d / (2 V))
float64 cmq
float64 cnr
float64 clp
bool mach_clamped                 # true when the Mach number was outside the database and clamped
