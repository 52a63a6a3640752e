# Run status from the dynamics node (latched).
std_msgs/Header header
uint8 RUNNING=0
uint8 FINISHED=1
uint8 ABORTED=2
uint8 status
uint64 final_step
string reason
float64 real_time_factor          # paced mode's factor (0: as fast as possible)
uint64 late_steps                 # paced mode: steps published more than LATE_TOLERANCE after their deadline
float64 max_lateness_s            # paced mode: the largest lateness of any step [s] (0 when none was late)
