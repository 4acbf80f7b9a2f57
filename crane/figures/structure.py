"""Pictures of the structure: the deflection shapes behind eq. (1)'s reduction factor.

Used by ``notebooks/01_mass_reduction.ipynb``; the numbers come from
:mod:`crane.analysis.structure` and :func:`crane.physics.formulas.mass_reduction_factor`.
"""
from crane.analysis.structure import frequency_matching_factor, shape_functions
from crane.physics import formulas


def draw_shape_factors(ax_shape, ax_square):
    """Draw both shapes and their squares with κ = ∫φ² dξ; returns the artists.

    The area under φ² is the share of the beam's mass that, moving with the
    midspan deflection q, carries the same kinetic energy:
    E_k = ½ (κ m_nk) q̇² (see :func:`crane.physics.formulas.mass_reduction_factor`).

    Parameters
    ----------
    ax_shape, ax_square : matplotlib Axes
        For φ(x/L) and for φ²(x/L).
    """
    xi, static, sine = shape_functions()
    made = []
    kappas = {"static": formulas.mass_reduction_factor("static"),
              "sine": formulas.mass_reduction_factor("sine")}
    styles = {"static": dict(color="#2c5d9e", label="static shape under a midspan load"),
              "sine": dict(color="#c0392b", ls="--", label=r"half sine $\sin(\pi x/L)$")}
    for key, phi in (("static", static), ("sine", sine)):
        made += ax_shape.plot(xi, phi, lw=2.0, **styles[key])
        label = f"{styles[key]['label']}: $\\kappa$ = {kappas[key]:.4f}"
        made += ax_square.plot(xi, phi**2, lw=2.0, **{**styles[key], "label": label})
        made.append(ax_square.fill_between(xi, phi**2, color=styles[key]["color"], alpha=0.12))
    made.append(ax_shape.annotate("trolley at midspan:\nfactor 1", xy=(0.5, 1.0), xytext=(0.6, 0.55),
                                  arrowprops=dict(arrowstyle="->", color="0.3"), fontsize=9))
    for ax in (ax_shape, ax_square):
        ax.set_xlabel("Position along the span $x/L$ [-]")
        ax.set_xlim(0.0, 1.0)
        ax.set_ylim(0.0, 1.55)
        ax.grid(alpha=0.3)
    ax_shape.set_ylabel(r"Deflection shape $\varphi = w/q$ [-]")
    ax_square.set_ylabel(r"$\varphi^2$ [-] (area $=\kappa$)")
    ax_shape.legend(loc="upper center", fontsize=8.5)
    ax_square.legend(loc="upper center", fontsize=8.5, title_fontsize=8.5,
                     title=f"eq. (1): 0.493; exact frequency: 48/$\\pi^4$ = {frequency_matching_factor():.4f}")
    return made

