"""The explorer classes of notebooks 01-08 (``crane.notebook``), for the tests that run each of them
(``tests/notebook/test_figure_view.py``, ``tests/notebook/test_explorer_steering.py``)."""


def explorers():
    from crane.notebook.factor import FactorBars, MapExplorer, SpeedExplorer
    from crane.notebook.forces import DampingExplorer, ForcesExplorer, GirderIdentityExplorer
    from crane.notebook.motion import BrakingExplorer, LiftingExplorer, RK4Explorer
    from crane.notebook.structure import MassReductionExplorer, StiffnessExplorer

    return [MassReductionExplorer, StiffnessExplorer, DampingExplorer, GirderIdentityExplorer, ForcesExplorer,
            LiftingExplorer, RK4Explorer, BrakingExplorer, FactorBars, SpeedExplorer, MapExplorer]
