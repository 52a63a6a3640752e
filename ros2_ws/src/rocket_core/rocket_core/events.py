"""Flight-event triggers shared by the models that detect them (kernels: rocket_core.jit)."""
from __future__ import annotations

from .jit import kernel


@kernel
def apogee_reached(in_flight: bool, motor_off: bool, v_down: float) -> bool:
    """The apogee trigger of dynamics (the event) and recovery (the drogue): in free flight, the motor
    off, and no longer climbing (downward velocity >= 0)."""
    return in_flight and motor_off and v_down >= 0.0
