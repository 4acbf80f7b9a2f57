"""Lagrange's equations of the three-mass model, derived symbolically with sympy.

From the velocities v = A_kin q̇ (eq. 12 for lifting), the kinetic energy (11),
the potential energy (21)/(26), the dissipation function (22) and the
non-potential force Q3 = F_p (lifting) or −F_k (lowering), Lagrange's
equation (10) gives the equations of motion. Set beside the printed
equations (23) and (27) they show the misprints (docs/model-notes.md).

For notebook 04's display: :func:`symbolic_mass_matrix` (the mass matrix from
the kinematic table of :mod:`crane.physics.model`), :func:`latex_of` and
:func:`kinetic_energy_latex` (LaTeX with dots for time derivatives).
"""
from functools import lru_cache

import sympy as sp

from crane.params.errors import check_choice
from crane.physics.model import CASES, KINEMATICS, VARIANTS

t = sp.Symbol("t")
m1, m2, m3, c1, c_ue, b1, b2, g, f_st = sp.symbols("m1 m2 m3 c1 c_ue b1 b2 g f_st", positive=True)
F = sp.Symbol("F")  # F_p (lifting) or F_k (lowering)
q = sp.Matrix([sp.Function(f"q{i}")(t) for i in (1, 2, 3)])
qd = q.diff(t)
qdd = qd.diff(t)


def _velocities(case, variant):
    """Velocities of (m1, m2, m3), written out from docs/model-notes.md: eq. (12) for
    lifting, as implied by eq. (27) for lowering, v3 = q̇3 in the rope-loaded
    extension; independent of the numeric table in :mod:`crane.physics.model`."""
    a, b, c = (x.diff(t) for x in q)
    if case == "lifting":
        v3 = c - a if variant == "paper" else c
        return sp.Matrix([a, a + b - c, v3])
    v3 = a + c if variant == "paper" else c
    return sp.Matrix([a, a + b + c, v3])


def energies(case="lifting", variant="paper"):
    """E_k (11), E_p (21)/(26), Φ (22) and the generalized forces, as sympy expressions."""
    check_choice("case", case, CASES)
    check_choice("variant", variant, VARIANTS)
    v = _velocities(case, variant)
    E_k = sp.Rational(1, 2) * (m1 * v[0] ** 2 + m2 * v[1] ** 2 + m3 * v[2] ** 2)
    s3 = 1 if case == "lifting" else -1
    E_p = c1 * q[0] ** 2 / 2 + c_ue * (q[1] + f_st) ** 2 / 2 + m2 * g * (-q[0] - q[1] + s3 * q[2])
    Phi = (b1 * qd[0] ** 2 + b2 * qd[1] ** 2) / 2
    Q = sp.Matrix([0, 0, F if case == "lifting" else -F])
    return E_k, E_p, Phi, Q


@lru_cache(maxsize=None)
def equations_of_motion(case="lifting", variant="paper"):
    """Left sides minus right sides of Lagrange's equation (10), one per q_i.

    The static stretch is substituted, f_st = m2 g / c_ue, so the rope line
    reads c_ue q2 as in (23) and (27).
    """
    E_k, E_p, Phi, Q = energies(case, variant)
    rows = []
    for i in range(3):
        lhs = sp.diff(E_k.diff(qd[i]), t) - E_k.diff(q[i]) + Phi.diff(qd[i]) + E_p.diff(q[i])
        rows.append(sp.expand((lhs - Q[i]).subs(f_st, m2 * g / c_ue)))
    return tuple(rows)


def printed_equations(case="lifting"):
    """Equations (23) and (27) as printed in the paper (left minus right side).

    The third line of (27) is printed with velocities; it is kept so.
    """
    if case == "lifting":
        return (
            (m1 + m2 + m3) * qdd[0] + m2 * qdd[1] - (m2 + m3) * qdd[2] + b1 * qd[0] + c1 * q[0] - m2 * g,
            m2 * qdd[0] + m2 * qdd[1] - m2 * qdd[2] + b2 * qd[1] + c_ue * q[1],
            -(m2 + m3) * qdd[0] - m2 * qdd[1] + (m2 + m3) * qdd[2] + m2 * g - F,
        )
    check_choice("case", case, CASES)
    return (
        (m1 + m2 + m3) * qdd[0] + m2 * qdd[1] + (m2 + m3) * qdd[2] + b1 * qd[0] + c1 * q[0] - m2 * g,
        m2 * qdd[0] + m2 * qdd[1] + m2 * qdd[2] + b2 * qd[1] + c_ue * q[1],
        (m2 + m3) * qd[0] + m2 * qd[1] + (m2 + m3) * qd[2] - (m2 * g - F),
    )


def printed_kinetic_energy(case="lifting"):
    """Equations (13) and (25) as printed, misprints included."""
    a, b, c = qd
    if case == "lifting":
        bracket = (m1 + m2 + m3) * a**2 + m2 * b**2 + (m2 + m3) * c**2 + 2 * m1 * a * b - 2 * (m2 + m3) * a * c - 2 * m2 * b * c
    else:
        check_choice("case", case, CASES)
        bracket = (m1 + m2 + m3) * a**2 + m2 * b**2 + (m2 + m3) * c**2 + 2 * m2 * a * b - 2 * (m2 + m3) * a * c + 2 * m2 * b * c
    return bracket / 2


def misprints(case="lifting"):
    """Differences derived − printed, line by line, as sympy expressions.

    Returns
    -------
    dict
        ``"kinetic_energy"``: derived E_k minus the printed (13)/(25);
        ``"equations"``: tuple of derived minus printed lines of (23)/(27).
        A zero means the printed formula agrees with the derivation.

    Examples
    --------
    >>> misprints("lifting")["kinetic_energy"]
    -m1*Derivative(q1(t), t)*Derivative(q2(t), t) + m2*Derivative(q1(t), t)*Derivative(q2(t), t)
    """
    E_k = energies(case)[0]
    derived = equations_of_motion(case)
    printed = printed_equations(case)
    return {
        "kinetic_energy": sp.expand(E_k - printed_kinetic_energy(case)),
        "equations": tuple(sp.expand(d - p) for d, p in zip(derived, printed)),
    }


def girder_identity(case="lifting", variant="paper"):
    """First line plus (lifting) or minus (lowering) the third, simplified.

    For the paper's model this is m1 q̈1 + b1 q̇1 + c1 q1 − F: the girder
    answers to the drive or brake force alone.
    """
    rows = equations_of_motion(case, variant)
    s3 = 1 if case == "lifting" else -1
    return sp.expand(rows[0] + s3 * rows[2])


def matrices(case="lifting", variant="paper"):
    """Mass, damping and stiffness matrices (sympy) read off the derived equations."""
    rows = sp.Matrix(equations_of_motion(case, variant))
    M = rows.jacobian(qdd)
    B = rows.jacobian(qd).subs({x: 0 for x in qdd})
    K = rows.jacobian(q).subs({x: 0 for x in list(qdd) + list(qd)})
    return M, B, K


# -- display: the mass matrix from the kinematics, LaTeX with dots (notebook 04) --
def symbolic_mass_matrix(case="lifting", variant="paper"):
    """Kinematic matrix A (v = A q̇) and mass matrix Aᵀ diag(m1, m2, m3) A, in sympy.

    E_k = ½ Σ m_i v_i² (eq. 11) = ½ q̇ᵀ (Aᵀ diag(m) A) q̇, so the mass matrix
    follows from the velocities alone (eq. 12 for lifting).

    Returns
    -------
    (A, M) : tuple of sympy.Matrix
    """
    check_choice("case", case, CASES)
    check_choice("variant", variant, VARIANTS)
    A = sp.Matrix(KINEMATICS[(case, variant)])
    return A, A.T * sp.diag(m1, m2, m3) * A


def dotted(expr):
    """Replace q_i(t) and its time derivatives by symbols q_i, q̇_i, q̈_i (for display)."""
    subs = {}
    for i in range(3):
        subs[qdd[i]] = sp.Symbol(rf"\ddot{{q}}_{{{i + 1}}}")
        subs[qd[i]] = sp.Symbol(rf"\dot{{q}}_{{{i + 1}}}")
    for i in range(3):
        subs[q[i]] = sp.Symbol(f"q_{{{i + 1}}}")
    # second derivatives first, so that q̇ is not replaced inside q̈
    out = expr
    for old in list(qdd) + list(qd) + list(q):
        out = out.subs(old, subs[old]) if hasattr(out, "subs") else out
    return out


def latex_of(expr, rhs=None, collect=None):
    """LaTeX of a sympy expression with dots for time derivatives; ``expr = rhs`` if given.

    Parameters
    ----------
    expr : sympy expression
    rhs : sympy expression or number, optional
        Right side; ``"expr = rhs"`` is returned.
    collect : sequence, optional
        Terms to collect by (e.g. ``qdd``: one coefficient per
        acceleration, as the paper prints its equations).

    Examples
    --------
    >>> latex_of(m1 * qd[0] ** 2)
    '\\\\dot{q}_{1}^{2} m_{1}'
    """
    out = dotted(sp.expand(expr) if collect is not None else expr)
    if collect is not None:
        out = sp.collect(out, [dotted(c) for c in collect])
    text = sp.latex(out)
    if rhs is not None:
        text += " = " + sp.latex(dotted(rhs))
    return text


def kinetic_energy_latex(E_k):
    """E_k as the paper prints (13) and (25): ½[...] with one coefficient per product of velocities."""
    a, b, c = qd
    products = [a * a, b * b, c * c, a * b, a * c, b * c]
    return r"E_k = \frac{1}{2}\left[" + latex_of(2 * E_k, collect=products) + r"\right]"
