# Parachute loads at t_k, published by the recovery node. The drag acts along the
# air-relative velocity through the CG (paper Section 2.4).
std_msgs/Header header            # stamp = t_k, frame_id = "base_link_frd"
uint64 step
float64[3] force_body_frd_n
float64 drag_area_m2              # total C_D S of all open canopies at t_k
float64 drag_area_rate_m2ps       # d(C_D S)/dt at t_k (inflation), for stage re-evaluation
float64 drag_area_max_m2          # C_D S that the inflation tends to (caps the rate)
bool drogue_deployed
bool main_deployed
float64 drogue_fill_fraction      # (t / t_f) clipped to [0, 1]
float64 main_fill_fraction
