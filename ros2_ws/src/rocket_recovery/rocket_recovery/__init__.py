"""Recovery: parachute triggers, inflation (Macha) and drag."""
