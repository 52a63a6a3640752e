# A discrete flight event (ignition, rail exit, burnout, apogee, deployments, touchdown).
std_msgs/Header header            # stamp = event time in sim time
uint64 step                       # lockstep step at which it was detected
string name
string source_node
float64 value                     # event-specific (e.g. apogee altitude, deployment airspeed)
float64[] state                   # 13-state when detected: ECEF r [m], ECEF v [m/s], q body->ECEF (w,x,y,z), body rates [rad/s]
