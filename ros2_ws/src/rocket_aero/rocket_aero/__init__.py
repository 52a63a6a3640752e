"""Aerodynamics: semi-empirical coefficient database and the paper's lookup; loads about the CG."""
