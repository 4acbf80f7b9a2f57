"""Numerics: the exact, RK4 and scipy solvers, their results, and the sweeps (the same phases
batched through the same propagator). Imports crane.params and crane.physics."""
