"""6-DoF rigid-body dynamics, mass properties, motor, launch rail; the node that owns sim time."""
