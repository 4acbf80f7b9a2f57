"""crane-dynamics: a bridge crane's girder, rope and hoist while the hoist starts and stops.

The three-mass model of the paper "Mathematical modelling of bridge crane
dynamics for the time of non-stationary regimes of working hoist mechanism" in SI:

>>> from crane import CraneParameters, solve
>>> result = solve(CraneParameters.from_table1(), "lifting")
>>> round(result.summary.psi_girder, 3)
1.473

Modules: ``parameters`` (Table 1, validation, slider rules), ``formulas``
(eqs. 1-9), ``models`` (eqs. 23 and 27), ``solvers`` (exact, rk4, scipy),
``results``, ``analysis`` (frequencies, energy, stress), ``standards``,
``derivation`` (sympy), ``plotting``, ``widgets``, ``cli``. Importing the
package has no side effects.
"""
from crane.params.errors import CraneInputError, DataFileError
from crane.params.parameters import CraneParameters
from crane.numerics.solvers import solve

__all__ = ["CraneParameters", "CraneInputError", "DataFileError", "solve"]
__version__ = "0.1.0"
