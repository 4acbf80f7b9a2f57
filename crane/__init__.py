"""crane-dynamics: a bridge crane's girder, rope and hoist while the hoist starts and stops.

The three-mass model of the paper "Mathematical modelling of bridge crane
dynamics for the time of non-stationary regimes of working hoist mechanism" in SI:

>>> from crane import CraneParameters, solve
>>> result = solve(CraneParameters.from_table1(), "lifting")
>>> round(result.summary.psi_girder, 3)
1.473

The package is built in layers; each imports only the layers below it:

- ``crane.params``: the parameter set, Table 1, units, errors, the slider rules;
- ``crane.physics``: eqs. (1)-(9), the model's matrices and phases (eqs. 23 and 27),
  the oscillator, lift-off, the symbolic derivation;
- ``crane.numerics``: the three solvers (exact, rk4, scipy), results, sweeps;
- ``crane.analysis``: frequencies, stress, the standards, what the notebooks compute;
- ``crane.figures``: Matplotlib figures, schematics, exports;
- ``crane.notebook``: the notebooks' widgets (ipywidgets);
- ``crane.cli``: ``python -m crane``.

``import crane`` loads only the first three (no Matplotlib, no ipywidgets) and
has no side effects.
"""
from crane.numerics.solvers import solve
from crane.params.errors import CraneInputError, DataFileError
from crane.params.parameters import CraneParameters

__all__ = ["CraneParameters", "CraneInputError", "DataFileError", "solve"]
__version__ = "0.1.0"
