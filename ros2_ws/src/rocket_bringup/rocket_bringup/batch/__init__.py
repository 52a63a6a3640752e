"""The batch runner: N flights along a batch axis through the shared model kernels (Monte Carlo)."""
