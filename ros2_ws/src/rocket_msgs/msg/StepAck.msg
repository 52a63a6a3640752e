# Lockstep acknowledgement: participant has finished step k (or is ready when step = READY).
std_msgs/Header header            # stamp = t_k
uint64 READY=18446744073709551615
uint64 step
string participant
