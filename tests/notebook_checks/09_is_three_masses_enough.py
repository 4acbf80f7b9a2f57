# Checks for notebooks/09_is_three_masses_enough.ipynb, run in its kernel after the notebook.
# The explorer is `explorer` (BeamExplorer); `studies` and `positions` are the tables of the notebook.
import numpy as np

from crane.analysis.beam import table1_crane, three_mass_at
from crane.numerics.solvers import solve
from crane.params.parameters import CraneParameters
from crane.physics.beam import BeamGirder, STEEL_ZETA

P0 = CraneParameters.from_table1()
G0 = BeamGirder.from_params(P0)


def _independent(modes=8, a_over_L=0.5, span=5.0, zeta=None, **sliders):
    """The beam solved here from the slider values, not by the explorer."""
    q = P0.varied(**sliders)
    g = G0.with_options(span=span, modes=modes, a_over_L=a_over_L, zeta=zeta)
    window = max(0.2, 2.5 / float(g.girder_frequencies_hz()[0]))
    return solve(q, "lifting", girder=g, dt=None, t_end=window).summary


# -- the default is Table 1's beam, 8 modes, midspan -------------------------------------------
explorer.set(modes=8, a_over_L=0.5, span=5.0, T=1.5, load=250.0, t_ms=0)
s = _independent()
assert abs(explorer.values["psi_q1"] - s.psi_girder) < 1e-12
assert f"{s.psi_girder:.3f}" in explorer.readout.value
# the plotted curve is the run's, its peak the summary's to the sampling
y = np.array(explorer.figure.q_beam.get_ydata())
assert abs(y.max() - s.q1_max_m * 1e3) < 2e-3 * s.q1_max_m * 1e3, (y.max(), s.q1_max_m)

# -- more modes: the moment factor rises, the deflection factor hardly moves --------------------
explorer.set(modes=1)
one = dict(explorer.values)
explorer.set(modes=9)
nine = dict(explorer.values)
assert nine["psi_moment"] > one["psi_moment"] + 0.15, (one, nine)
assert abs(nine["psi_q1"] - one["psi_q1"]) < 2e-3
assert abs(nine["psi_moment"] - _independent(modes=9).psi_moment) < 1e-12

# -- the trolley moves: the marker goes with it, the three masses at a are solved at a ---------------
explorer.set(modes=8, a_over_L=0.2)
assert float(explorer.figure.trolley.get_xdata()[0]) == 0.2
s = _independent(a_over_L=0.2)
assert abs(explorer.values["psi_q1"] - s.psi_girder) < 1e-12
three = solve(three_mass_at(table1_crane(P0), 0.2), "lifting", t_end=0.2).summary.psi_girder
assert abs(explorer.values["psi_three"] - three) < 1e-9

# -- the time slider redraws the girder along the span, without a new solve ---------------------------
run = explorer.result
w0 = np.array(explorer.figure.shape.get_ydata())
explorer.set(t_ms=25)
assert explorer.result is run
w25 = np.array(explorer.figure.shape.get_ydata())
assert np.max(np.abs(w25 - w0)) > 0.1, "the girder did not move with t"

# -- steel damping: a larger factor -------------------------------------------------------------------------
explorer.set(a_over_L=0.5)
explorer.damping.value = "steel"
assert abs(explorer.values["psi_q1"] - _independent(zeta=STEEL_ZETA).psi_girder) < 1e-12
assert explorer.values["psi_q1"] > 1.7
explorer.damping.value = "crane"

# -- the tables of the notebook ---------------------------------------------------------------------------
assert [r["modes"] for r in studies[0]["rows"]] == [1, 2, 4, 8, 16, 32, 64]
assert studies[0]["within"]["psi_q1"] == 1 and studies[0]["within"]["psi_moment"] == 64
assert all(r["psi_three_mass"] >= r["psi_q1"] for r in positions)
print("notebook 09 checks passed")
