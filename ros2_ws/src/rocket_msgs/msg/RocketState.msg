# Rigid-body state of the vehicle at sim time t_k, published by the dynamics node.
# Internal frames: ECEF (WGS-84), local NED at the vehicle, body FRD (x nose, y starboard, z down).
std_msgs/Header header            # stamp = t_k (sim time), frame_id = "ecef"
uint64 step                       # lockstep index k

float64[3] position_ecef_m        # centre of gravity, ECEF
float64[3] velocity_ecef_mps      # Earth-relative velocity, ECEF axes
float64[4] quaternion_body_to_ecef  # [w, x, y, z], v_ecef = R(q) v_body
float64[3] omega_body_frd_radps   # angular rate relative to inertial space, body FRD

# Derived, for consumers that should not redo geodesy
float64 latitude_deg              # geodetic, WGS-84
float64 longitude_deg
float64 altitude_m                # height above the WGS-84 ellipsoid
float64 height_agl_m              # height above the launch-site ground plane
float64[3] velocity_ned_mps       # Earth-relative velocity in local NED
float64[4] quaternion_body_to_ned # [w, x, y, z], v_ned = R(q) v_body
float64[3] gravity_ned_mps2       # gravitational + centrifugal acceleration at the CG, NED

# Mass properties and propulsion at t_k
float64 mass_kg
float64 cg_from_nose_m
float64[3] inertia_body_kgm2      # principal moments Ixx, Iyy, Izz about the CG
float64 thrust_n
float64[3] thrust_force_body_frd_n
float64[3] specific_force_body_frd_mps2  # mean non-gravitational acceleration over the last exchange step (an IMU's delta-v / dt)

uint8 PHASE_PAD=0
uint8 PHASE_RAIL=1
uint8 PHASE_FLIGHT=2
uint8 PHASE_LANDED=3
uint8 phase
