"""The model's physics: eqs. (1)-(9) of the paper, the three-mass model's matrices and phases
(eqs. 23 and 27), the damped oscillator, lift-off and the symbolic derivation. Imports only
crane.params."""
