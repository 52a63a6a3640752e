"""Environment: US Standard Atmosphere 1976 and mean wind at the vehicle."""
