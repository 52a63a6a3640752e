# Run status from the dynamics node (latched).
std_msgs/Header header
uint8 RUNNING=0
uint8 FINISHED=1
uint8 ABORTED=2
uint8 status
uint64 final_step
string reason
