"""Schematics of the paper's lost Figs. 1-4 and an animation of the three-mass model.

The paper's figures did not survive; these are clean redrawings from its text:

- Fig. 1, :func:`draw_bridge_crane`: the bridge crane (girder, end carriages,
  rails, trolley with hoist, hook and load, span L).
- Fig. 2, :func:`draw_lifting_model`: the three-mass model while lifting.
- Fig. 3, :func:`draw_vertical_plan`: the vertical plan with H, l, y2 and BC
  of eqs. (18)-(19).
- Fig. 4, :func:`draw_lowering_model`: the model while braking a lowering load.

How the model is drawn (one picture for both cases, consistent with the
kinematics of eq. (12) and of eq. (27), see ``crane.physics.model.KINEMATICS``):
the girder's reduced mass m1 stands on its spring c1 and damper b1 (the
girder's bending, down to the rails); the mechanism's reduced mass m3 rides on
m1 and moves along it by q3 (up while lifting, down while lowering); the rope
hangs from m3 through m1 to the load m2, with the rope spring c_ue and the
damper b2. Then the absolute velocities are exactly those of the paper:
lifting v1 = q̇1 (down), v3 = q̇3 − q̇1 (up), v2 = q̇1 + q̇2 − q̇3 (down);
lowering v3 = q̇1 + q̇3 and v2 = q̇1 + q̇2 + q̇3 (down). The drive force F_p
(or the brake force F_k) acts between m1 and m3: on m3 and, reversed, on the
girder, which is why the girder answers to F_p alone
(m1 q̈1 + b1 q̇1 + c1 q1 = F_p, see ``crane.physics.derivation.girder_identity``).

Every ``draw_*`` function draws on a given Matplotlib ``ax``, hides its axes
(a schematic has no scale), and returns the list of artists it made.
Nothing here changes Matplotlib's global style.
"""
import numpy as np
from matplotlib.animation import FuncAnimation
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, FancyArrowPatch, Polygon, Rectangle

from crane.figures.plotting import freeze_layout, screen_figure
from crane.params.errors import check_choice, check_positive
from crane.params.units import KN, MM

# colours: one per body, forces red, coordinates dark blue
INK = "0.15"
GIRDER = "#9db8d9"
LOAD = "#e8b46a"
MECHANISM = "#9ccc9c"
FORCE = "#c0392b"
COORD = "#1f3a93"
GHOST = "0.55"
TRACE = "#2c5d9e"

# layout of the three-mass picture, in drawing units, y up
SUPPORT_Y = 3.55          # top of the supports of c1 and b1 (the rails' level)
M1_BOTTOM = 4.6           # bottom of m1 at zero displacement
M1_W, M1_H = 3.0, 0.5
M3_W, M3_H = 1.4, 0.6
M2_W, M2_H = 1.1, 0.6
GAP = {"lifting": 0.75, "braking": 1.15}   # m1 top to m3 bottom (room for q3)
ROPE_DROP = 2.9           # m3 bottom to the rope's crossbar
ROPE_SPAN = 1.25          # crossbar to m2 top (c_ue and b2)
X_C1, X_B1 = -1.05, 1.05  # girder spring and damper
X_CUE, X_B2 = -0.3, 0.3   # rope spring and damper


# -- primitives ---------------------------------------------------------------
def zigzag(x, y0, y1, coils=5, width=0.24, lead=0.15):
    """Points of a zigzag spring from (x, y0) to (x, y1) [drawing units].

    Straight leads of length ``lead`` at both ends (shortened if the spring is
    shorter than two leads) and ``coils`` full zigzags between them.

    Returns
    -------
    xs, ys : ndarray
    """
    length = y1 - y0
    sign = 1.0 if length >= 0 else -1.0
    lead = min(lead, 0.25 * abs(length))
    inner = np.linspace(y0 + sign * lead, y1 - sign * lead, 2 * coils + 1)
    offsets = np.zeros(2 * coils + 1)
    offsets[1:-1] = width / 2 * np.where(np.arange(1, 2 * coils) % 2 == 1, 1.0, -1.0)
    xs = np.concatenate([[x], x + offsets, [x]])
    ys = np.concatenate([[y0], inner, [y1]])
    return xs, ys


class Spring:
    """A zigzag spring drawn as one Line2D whose ends can move."""

    def __init__(self, ax, x, y0, y1, coils=5, width=0.24, **style):
        self.x, self.coils, self.width = x, coils, width
        self.line = Line2D([], [], color=style.pop("color", INK), lw=style.pop("lw", 1.4),
                           solid_joinstyle="miter", **style)
        ax.add_line(self.line)
        self.update(y0, y1)

    def update(self, y0, y1):
        """Move the spring's ends to y0 and y1 [drawing units]."""
        self.line.set_data(*zigzag(self.x, y0, y1, self.coils, self.width))

    @property
    def artists(self):
        return [self.line]


class Dashpot:
    """A viscous damper: cylinder fixed to the y0 end, piston to the y1 end.

    The cylinder and the piston rod keep the lengths they have at the
    reference position, so the piston slides in the cylinder as the ends move.
    """

    def __init__(self, ax, x, y0, y1, width=0.26, **style):
        length = y1 - y0
        self.x, self.width = x, width
        self.sign = 1.0 if length >= 0 else -1.0
        self.lead = 0.28 * abs(length)       # rod from y0 to the cylinder's base
        self.cylinder = 0.44 * abs(length)   # depth of the cylinder
        self.rod = 0.47 * abs(length)        # piston plate to the y1 end
        kw = dict(color=style.pop("color", INK), lw=style.pop("lw", 1.4), **style)
        self.body = Line2D([], [], **kw)
        self.piston = Line2D([], [], **kw)
        ax.add_line(self.body)
        ax.add_line(self.piston)
        self.update(y0, y1)

    def update(self, y0, y1):
        """Move the damper's ends to y0 and y1 [drawing units]."""
        x, w, s = self.x, self.width, self.sign
        base = y0 + s * self.lead
        top = base + s * self.cylinder
        self.body.set_data([x, x, np.nan, x - w / 2, x - w / 2, x + w / 2, x + w / 2],
                           [y0, base, np.nan, top, base, base, top])
        plate = y1 - s * self.rod
        self.piston.set_data([x - 0.38 * w, x + 0.38 * w, np.nan, x, x], [plate, plate, np.nan, plate, y1])

    @property
    def artists(self):
        return [self.body, self.piston]


class Box:
    """A mass drawn as a rectangle with its label inside; movable vertically."""

    def __init__(self, ax, x, bottom, width, height, color, label, detail=None, ghost=False):
        self.width, self.height = width, height
        style = dict(facecolor="none", edgecolor=GHOST, lw=1.0, ls="--") if ghost else \
            dict(facecolor=color, edgecolor=INK, lw=1.4)
        self.rect = Rectangle((x - width / 2, bottom), width, height, zorder=3, **style)
        ax.add_patch(self.rect)
        self.texts = []
        if label:
            self.texts.append(ax.text(x, 0, label, ha="center", va="center", fontsize=12, zorder=4,
                                      color=GHOST if ghost else INK))
        if detail:
            self.texts.append(ax.text(x, 0, detail, ha="center", va="center", fontsize=8.5, zorder=4,
                                      color=GHOST if ghost else INK))
        self.set_bottom(bottom)

    def set_bottom(self, bottom):
        """Move the box so that its bottom is at ``bottom`` [drawing units]."""
        self.rect.set_y(bottom)
        x = self.rect.get_x() + self.width / 2
        if len(self.texts) == 1:
            self.texts[0].set_position((x, bottom + self.height / 2))
        elif len(self.texts) == 2:
            self.texts[0].set_position((x, bottom + 0.66 * self.height))
            self.texts[1].set_position((x, bottom + 0.28 * self.height))

    @property
    def bottom(self):
        return self.rect.get_y()

    @property
    def top(self):
        return self.rect.get_y() + self.height

    @property
    def artists(self):
        return [self.rect, *self.texts]


def arrow(ax, start, end, color=INK, lw=1.6, style="-|>", mutation_scale=13, **kw):
    """An arrow from ``start`` to ``end`` (data coordinates); returns the patch.

    Move it later with ``patch.set_positions(start, end)``.
    """
    patch = FancyArrowPatch(start, end, arrowstyle=style, mutation_scale=mutation_scale,
                            color=color, lw=lw, shrinkA=0, shrinkB=0, zorder=5, **kw)
    ax.add_patch(patch)
    return patch


def ground(ax, x0, x1, y, depth=0.14, n=None, below=True):
    """A hatched ground line from x0 to x1 at height y; returns its artists."""
    sign = -1.0 if below else 1.0
    line = Line2D([x0, x1], [y, y], color=INK, lw=1.8)
    n = n or max(int(round((x1 - x0) / 0.14)), 2)
    xs = np.linspace(x0, x1 - depth, n)
    hx = np.column_stack([xs + depth, xs, np.full(n, np.nan)]).ravel()
    hy = np.column_stack([np.full(n, y), np.full(n, y + sign * depth), np.full(n, np.nan)]).ravel()
    hatch = Line2D(hx, hy, color=INK, lw=0.8)
    ax.add_line(line)
    ax.add_line(hatch)
    return [line, hatch]


def dimension(ax, a, b, text, *, vertical=True, offset=(0.12, 0.0), ticks=0.12, ha="left",
              fontsize=11, color=INK):
    """A dimension line with arrowheads at both ends and its label.

    Parameters
    ----------
    a, b : (float, float)
        End points [drawing units].
    text : str
        Label, the quantity and, where a number appears, its unit.
    vertical : bool
        Orientation of the small end ticks (perpendicular to the line).
    offset : (float, float)
        Label offset from the middle of the line.

    Returns
    -------
    list of Artist
    """
    (xa, ya), (xb, yb) = a, b
    line = arrow(ax, a, b, color=color, lw=1.0, style="<|-|>", mutation_scale=10)
    if vertical:
        tx = [xa - ticks, xa + ticks, np.nan, xb - ticks, xb + ticks]
        ty = [ya, ya, np.nan, yb, yb]
    else:
        tx = [xa, xa, np.nan, xb, xb]
        ty = [ya - ticks, ya + ticks, np.nan, yb - ticks, yb + ticks]
    tick = Line2D(tx, ty, color=color, lw=1.0)
    ax.add_line(tick)
    label = ax.text((xa + xb) / 2 + offset[0], (ya + yb) / 2 + offset[1], text, ha=ha, va="center",
                    fontsize=fontsize, color=color)
    return [line, tick, label]


def _finish(ax, xlim, ylim):
    """Schematic axes: equal aspect, fixed limits, no axis lines or ticks."""
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_aspect("equal")
    ax.set_axis_off()


def _fmt_kn_cm(value_si):
    """A stiffness [N/m] or damping [N s/m] in Table 1's units (kN/cm, kNs/cm)."""
    return f"{value_si / 1e5:.4g}"


# -- Fig. 1: the bridge crane ---------------------------------------------------
def draw_bridge_crane(ax, span_label="$L$ (span)"):
    """Fig. 1: a bridge crane in elevation, with its span L marked.

    Two runway rails on columns, the end carriages on their wheels, the main
    girder between them, the trolley with the hoist (drum and motor) at
    midspan, the rope, the hook block and the load.

    Parameters
    ----------
    ax : matplotlib Axes
    span_label : str
        Text of the span dimension (e.g. ``"$L$ = 5 m (assumed)"``).

    Returns
    -------
    list of Artist
    """
    L = 10.0
    made = []
    girder_top = 8.45
    made += ground(ax, -1.6, L + 1.6, 0.0)
    for xr in (0.0, L):
        column = Rectangle((xr - 0.22, 0.0), 0.44, 6.35, facecolor="0.85", edgecolor=INK, lw=1.0)
        runway = Rectangle((xr - 0.38, 6.35), 0.76, 0.55, facecolor="0.7", edgecolor=INK, lw=1.0)
        rail = Rectangle((xr - 0.1, 6.9), 0.2, 0.1, facecolor="0.3", edgecolor=INK, lw=0.8)
        carriage = Rectangle((xr - 0.75, 7.26), 1.5, 0.5, facecolor="0.75", edgecolor=INK, lw=1.2, zorder=2)
        wheel = Circle((xr, 7.13), 0.13, facecolor="0.45", edgecolor=INK, lw=1.0, zorder=2)
        for patch in (column, runway, rail, carriage, wheel):
            ax.add_patch(patch)
            made.append(patch)
    girder = Polygon([(-0.6, 7.76), (1.6, 7.3), (L - 1.6, 7.3), (L + 0.6, 7.76), (L + 0.6, girder_top),
                      (-0.6, girder_top)], closed=True, facecolor=GIRDER, edgecolor=INK, lw=1.4, zorder=3)
    ax.add_patch(girder)
    made.append(girder)
    xm = L / 2
    trolley = Rectangle((xm - 1.1, 8.62), 2.2, 0.55, facecolor="0.8", edgecolor=INK, lw=1.2, zorder=4)
    wheels = [Circle((xm + dx, 8.535), 0.085, facecolor="0.45", edgecolor=INK, lw=0.8, zorder=4)
              for dx in (-0.75, 0.75)]
    drum = Circle((xm + 0.32, 9.5), 0.32, facecolor=MECHANISM, edgecolor=INK, lw=1.2, zorder=5)
    motor = Rectangle((xm - 0.95, 9.17), 0.7, 0.55, facecolor=MECHANISM, edgecolor=INK, lw=1.0, zorder=5)
    for patch in (trolley, *wheels, drum, motor):
        ax.add_patch(patch)
        made.append(patch)
    rope = Line2D([xm, xm], [9.5, 4.85], color=INK, lw=1.3, zorder=6)
    block = Rectangle((xm - 0.25, 4.35), 0.5, 0.5, facecolor="0.6", edgecolor=INK, lw=1.0, zorder=6)
    # a J-shaped hook: the shank, then an arc round its lowest point and up the other side
    turn = np.linspace(0.0, -(np.pi + 0.7), 30)
    hook_x, hook_y = xm - 0.11 + 0.11 * np.cos(turn), 4.1 + 0.11 * np.sin(turn)
    hook = Line2D(np.r_[xm, hook_x], np.r_[4.35, hook_y], color=INK, lw=1.6, zorder=6)
    slings = Line2D([xm - 0.75, xm - 0.11, xm + 0.75], [3.35, 3.99, 3.35], color=INK, lw=1.0, zorder=6)
    load = Rectangle((xm - 0.9, 2.05), 1.8, 1.3, facecolor=LOAD, edgecolor=INK, lw=1.4, zorder=6)
    ax.add_line(rope)
    ax.add_line(hook)
    ax.add_line(slings)
    ax.add_patch(block)
    ax.add_patch(load)
    made += [rope, hook, slings, block, load]
    made.append(ax.text(xm, 2.7, "load", ha="center", va="center", fontsize=10, zorder=7))
    made.append(ax.text(2.9, 7.9, "main girder", ha="center", va="center", fontsize=10, zorder=7))

    def note(text, xy, xytext, **kw):
        made.append(ax.annotate(text, xy=xy, xytext=xytext, fontsize=9.5, ha=kw.pop("ha", "center"),
                                va=kw.pop("va", "center"),
                                arrowprops=dict(arrowstyle="-", color="0.35", lw=0.8, shrinkA=2, shrinkB=1),
                                zorder=8, **kw))

    note("trolley with hoist\n(drum and motor)", (xm - 0.9, 9.5), (xm - 3.2, 10.05))
    note("end carriage", (-0.4, 7.5), (-1.25, 5.6), ha="center")
    note("rail on\nrunway beam", (L + 0.1, 6.95), (L + 1.35, 5.3))
    note("rope", (xm, 6.0), (xm + 1.3, 6.0), ha="left")
    note("hook block", (xm + 0.25, 4.6), (xm + 1.3, 4.6), ha="left")
    note("suspension point\n(midspan)", (xm, 7.3), (xm - 2.6, 6.25))
    # span between the rail centres
    for xr in (0.0, L):
        ext = Line2D([xr, xr], [7.0, 11.05], color="0.4", lw=0.8, ls=(0, (4, 3)))
        ax.add_line(ext)
        made.append(ext)
    made += dimension(ax, (0.0, 10.85), (L, 10.85), span_label, vertical=False, offset=(0.0, 0.32), ha="center")
    _finish(ax, (-2.3, L + 2.3), (-0.3, 11.6))
    return made


# -- Figs. 2 and 4: the three-mass model -----------------------------------------
class ThreeMassDrawing:
    """The three-mass model of Fig. 2 (lifting) or Fig. 4 (lowering), movable.

    Parameters
    ----------
    ax : matplotlib Axes
    case : {"lifting", "braking"}
        ``"braking"`` is the paper's lowering case (Fig. 4).
    params : CraneParameters, optional
        If given, masses, stiffnesses and damping carry their Table 1 values
        (in Table 1's units) beside the symbols.
    annotate : bool
        Draw the coordinate arrows q1, q2, q3, the force on m3 and its
        reaction on the girder, and the load's weight.
    ghosts : bool
        Dashed outlines of the three masses at zero displacement (for the
        animation: the reference the exaggerated displacements start from).

    Notes
    -----
    :meth:`place` moves the bodies by absolute shifts in drawing units (up
    positive); springs and dampers follow their ends. Shifts for a solution
    are computed by :class:`ModelAnimation`.
    """

    def __init__(self, ax, case="lifting", params=None, annotate=True, ghosts=False):
        check_choice("case", case, tuple(GAP))
        self.ax, self.case, self.params = ax, case, params
        self.up = 1.0 if case == "lifting" else -1.0   # direction of +q3 for m3
        p = params
        made = []
        for x0, x1 in ((-1.5, -0.6), (0.6, 1.5)):
            made += ground(ax, x0, x1, SUPPORT_Y)
        m3_bottom = M1_BOTTOM + M1_H + GAP[case]
        m2_top = m3_bottom - ROPE_DROP - ROPE_SPAN
        if ghosts:
            for x, bottom, w, h in ((0.0, M1_BOTTOM, M1_W, M1_H), (0.0, m3_bottom, M3_W, M3_H),
                                    (0.0, m2_top - M2_H, M2_W, M2_H)):
                made += Box(ax, x, bottom, w, h, None, None, ghost=True).artists
        self.c1 = Spring(ax, X_C1, SUPPORT_Y, M1_BOTTOM)
        self.b1 = Dashpot(ax, X_B1, SUPPORT_Y, M1_BOTTOM)
        self.rope = Line2D([], [], color=INK, lw=1.5, zorder=2)
        self.crossbar = Line2D([], [], color=INK, lw=2.0, zorder=2)
        ax.add_line(self.rope)
        ax.add_line(self.crossbar)
        self.guides = Line2D([], [], color="0.35", lw=2.2, solid_capstyle="butt", zorder=2)
        ax.add_line(self.guides)
        m3_value = p.m3(case) if p is not None else None
        self.m1 = Box(ax, 0.0, M1_BOTTOM, M1_W, M1_H, GIRDER, "$m_1$", p and f"{p.m1:g} kg")
        self.m3 = Box(ax, 0.0, m3_bottom, M3_W, M3_H, MECHANISM, "$m_3$", p and f"{m3_value:g} kg")
        self.m2 = Box(ax, 0.0, m2_top - M2_H, M2_W, M2_H, LOAD, "$m_2$", p and f"{p.m2:g} kg")
        self.c_ue = Spring(ax, X_CUE, m3_bottom - ROPE_DROP, m2_top, coils=4, width=0.2)
        self.b2 = Dashpot(ax, X_B2, m3_bottom - ROPE_DROP, m2_top, width=0.22)
        made += [*self.c1.artists, *self.b1.artists, self.rope, self.crossbar, self.guides,
                 *self.m1.artists, *self.m3.artists, *self.m2.artists, *self.c_ue.artists, *self.b2.artists]

        # symbols beside the elements; they move with the bodies they belong to
        def unit(value, symbol, units):
            return symbol if p is None else f"{symbol}\n{_fmt_kn_cm(value)} {units}"

        self.labels = {
            "c1": ax.text(0, 0, unit(p and p.c1, "$c_1$", "kN/cm"), ha="right", va="center", fontsize=10.5),
            "b1": ax.text(0, 0, unit(p and p.b1, "$b_1$", "kNs/cm"), ha="left", va="center", fontsize=10.5),
            "c_ue": ax.text(0, 0, unit(p and p.c_ue, "$c_{ue}$", "kN/cm"), ha="right", va="center", fontsize=10.5),
            "b2": ax.text(0, 0, unit(p and p.b2, "$b_2$", "kNs/cm"), ha="left", va="center", fontsize=10.5),
        }
        made += list(self.labels.values())
        self.arrows, self.arrow_labels, self.arrow_positions = {}, {}, {}
        if annotate:
            force = "$F_p$" if case == "lifting" else "$F_k$"
            for name, color, text in (("q1", COORD, "$q_1$"), ("q2", COORD, "$q_2$"), ("q3", COORD, "$q_3$"),
                                      ("F", FORCE, force), ("F_reaction", FORCE, force),
                                      ("weight", "0.4", "$m_2 g$")):
                self.arrows[name] = arrow(ax, (0, 0), (0, 1), color=color)
                self.arrow_labels[name] = ax.text(0, 0, text, color=color, fontsize=11.5, ha="left", va="center")
            # the force's labels clear of m3's guide rails (they run through the places beside the
            # arrows): F left of its arrow, above the rails and m3 (q3's label is on the right);
            # the girder's reaction left of its arrow
            self.arrow_labels["F"].set(verticalalignment="bottom", horizontalalignment="right")
            self.arrow_labels["F_reaction"].set_horizontalalignment("right")
            if case == "braking":
                self.arrows["v"] = arrow(ax, (0, 0), (0, 1), color=COORD, lw=1.2, linestyle="--")
                self.arrow_labels["v"] = ax.text(0, 0, r"$\dot q_3(0) = v_{diz}$", color=COORD, fontsize=10.5,
                                                 ha="right", va="center")
            made += list(self.arrows.values()) + list(self.arrow_labels.values())
        self.artists = made
        self._force_length = 0.55
        self.place(0.0, 0.0, 0.0)
        _finish(ax, (-2.75, 2.75), (0.35, m3_bottom + M3_H + 1.05))

    def place(self, shift1, shift2, shift3, force_ratio=1.0, cross_shift=None):
        """Move m1, m2 and m3 by absolute shifts [drawing units, up positive].

        ``force_ratio`` scales the arrow of the drive/brake force (1: its
        reference length); the animation passes F/Q. ``cross_shift`` moves
        the crossbar where rope spring and damper begin (default: with m3,
        the straight rope above it being inextensible).
        """
        m1_bottom = M1_BOTTOM + shift1
        m3_bottom = M1_BOTTOM + M1_H + GAP[self.case] + shift3
        cross = M1_BOTTOM + M1_H + GAP[self.case] - ROPE_DROP + (shift3 if cross_shift is None else cross_shift)
        m2_top = M1_BOTTOM + M1_H + GAP[self.case] - ROPE_DROP - ROPE_SPAN + shift2
        self.m1.set_bottom(m1_bottom)
        self.m3.set_bottom(m3_bottom)
        self.m2.set_bottom(m2_top - M2_H)
        self.c1.update(SUPPORT_Y, m1_bottom)
        self.b1.update(SUPPORT_Y, m1_bottom)
        self.c_ue.update(cross, m2_top)
        self.b2.update(cross, m2_top)
        self.rope.set_data([0.0, 0.0], [m3_bottom, cross])
        self.crossbar.set_data([X_CUE - 0.06, X_B2 + 0.06], [cross, cross])
        g = M3_W / 2 + 0.09
        m1_top = m1_bottom + M1_H
        guide_top = m1_top + GAP[self.case] + M3_H + 0.45
        self.guides.set_data([-g, -g, np.nan, g, g], [m1_top, guide_top, np.nan, m1_top, guide_top])
        mid_c1 = 0.5 * (SUPPORT_Y + m1_bottom)
        self.labels["c1"].set_position((X_C1 - 0.22, mid_c1))
        self.labels["b1"].set_position((X_B1 + 0.22, mid_c1))
        mid_rope = 0.5 * (cross + m2_top)
        self.labels["c_ue"].set_position((X_CUE - 0.2, mid_rope))
        self.labels["b2"].set_position((X_B2 + 0.2, mid_rope))
        if not self.arrows:
            return
        L = 0.45
        y1 = m1_bottom + M1_H / 2
        self._set_arrow("q1", (1.75, y1), (1.75, y1 - L), (0.08, -L / 2))
        y3 = m3_bottom + M3_H / 2
        self._set_arrow("q3", (1.05, y3), (1.05, y3 + self.up * L), (0.08, self.up * L / 2))
        y2 = m2_top - M2_H / 2
        self._set_arrow("q2", (0.9, y2), (0.9, y2 - L), (0.08, -L / 2))
        yw = m2_top - M2_H
        self._set_arrow("weight", (0.0, yw), (0.0, yw - 0.4), (0.1, -0.22))
        length = self._force_length * max(force_ratio, 0.0)
        top3 = m3_bottom + M3_H
        self._set_arrow("F", (0.0, top3), (0.0, top3 + length), (-0.1, max(guide_top, top3) + 0.03 - top3))
        self._set_arrow("F_reaction", (-1.15, m1_top + length), (-1.15, m1_top), (-0.1, -length / 2))
        if "v" in self.arrows:
            self._set_arrow("v", (-1.1, y3 + 0.2), (-1.1, y3 - 0.3), (-0.08, 0.0))

    def _set_arrow(self, name, start, end, label_offset):
        self.arrow_positions[name] = (start, end)
        self.arrows[name].set_positions(start, end)
        self.arrow_labels[name].set_position((start[0] + label_offset[0], start[1] + label_offset[1]))


def draw_lifting_model(ax, params=None):
    """Fig. 2: the three-mass model while lifting; returns the artists.

    m1 on c1 and b1, m3 (the hoist mechanism reduced to the rope) driven by
    F_p against the girder, the rope c_ue with b2 to the load m2, and the
    coordinates q1 (girder, down), q2 (rope elongation), q3 (drum travel,
    rope reeled in). ``params`` adds Table 1's values.
    """
    return ThreeMassDrawing(ax, "lifting", params).artists


def draw_lowering_model(ax, params=None):
    """Fig. 4: the model while the brake stops a lowering load; returns the artists.

    As Fig. 2, with q3 the rope paid out (down), the brake force F_k on m3
    against the motion and the initial drum speed q̇3(0) = v_diz, eq. (28).
    """
    return ThreeMassDrawing(ax, "braking", params).artists


# -- Fig. 3: the vertical plan ------------------------------------------------------
def draw_vertical_plan(ax, params=None):
    """Fig. 3: the crane in the vertical plane with H, l, y2 and BC, eqs. (18)-(19).

    Drawn not to scale with exaggerated q1, q2, q3: the girder at the lifting
    height H deflects by q1 at midspan (point B); the rope BC = l − q3 (19),
    stretched by q2, carries the load at the height y2 = H − q1 − BC − q2 (18).
    The dashed load is the reference position q = 0, at H − l.

    Parameters
    ----------
    ax : matplotlib Axes
    params : CraneParameters, optional
        If given, Table 1's H and l are written beside the symbols [m].

    Returns
    -------
    list of Artist
    """
    L, H, l = 10.0, 6.0, 4.5       # H : l as in Table 1 (2 m : 1.5 m)
    q1, q3, q2 = 0.55, 1.6, 0.55   # exaggerated
    xm = L / 2
    made = ground(ax, -1.2, L + 1.2, 0.0)
    xi = np.linspace(0.0, 1.0, 101)
    half = np.minimum(xi, 1.0 - xi)
    shape = 3 * half - 4 * half**3           # static shape under a midspan load, 1 at midspan
    straight = Line2D([0, L], [H, H], color=GHOST, lw=1.2, ls="--")
    bent = Line2D(L * xi, H - q1 * shape, color=GIRDER, lw=4.0, solid_capstyle="round")
    for line in (straight, bent):
        ax.add_line(line)
        made.append(line)
    for xs in (0.0, L):
        pin = Polygon([(xs, H), (xs - 0.28, H - 0.42), (xs + 0.28, H - 0.42)], closed=True,
                      facecolor="white", edgecolor=INK, lw=1.2, zorder=3)
        ax.add_patch(pin)
        made.append(pin)
        made += ground(ax, xs - 0.4, xs + 0.4, H - 0.42, depth=0.12)
    yB = H - q1
    yC = yB - (l - q3)
    yD = yC - q2
    rope = Line2D([xm, xm], [yB, yC], color=INK, lw=1.5)
    ax.add_line(rope)
    made.append(rope)
    made += Spring(ax, xm, yC, yD, coils=3, width=0.22).artists
    load = Rectangle((xm - 0.6, yD - 0.65), 1.2, 0.65, facecolor=LOAD, edgecolor=INK, lw=1.4, zorder=3)
    ghost = Rectangle((xm - 0.6, H - l - 0.65), 1.2, 0.65, facecolor="none", edgecolor=GHOST, lw=1.0, ls="--",
                      zorder=4)
    ax.add_patch(load)
    ax.add_patch(ghost)
    made += [load, ghost]
    made.append(ax.text(xm, yD - 0.33, "$m_2$", ha="center", va="center", fontsize=12, zorder=4))
    for name, y, dx in (("B", yB, -0.18), ("C", yC, -0.18), ("D", yD, -0.7)):
        dot, = ax.plot([xm], [y], "o", color=INK, ms=4, zorder=5)
        made.append(dot)
        made.append(ax.text(xm + dx, y, name, ha="right", va="center", fontsize=11, zorder=5))
    with_value = (lambda s, v: f"{s} = {v:g} m") if params is not None else (lambda s, v: s)
    Hv, lv = (params.H, params.l) if params is not None else (None, None)
    made += dimension(ax, (-0.75, 0.0), (-0.75, H), with_value("$H$", Hv), offset=(-0.12, 0.0), ha="right")
    made += dimension(ax, (3.3, H), (3.3, H - l), with_value("$l$", lv), offset=(-0.12, 0.0), ha="right")
    made.append(ax.text(3.3 - 0.12, H - l - 0.1, "reference\n($q = 0$)", ha="right", va="top", fontsize=8.5,
                        color=GHOST))
    xd = 7.0
    for y in (H, yB, yC, yD):
        ext = Line2D([xm + 0.1, xd + 0.15], [y, y], color="0.5", lw=0.7, ls=(0, (3, 3)))
        ax.add_line(ext)
        made.append(ext)
    made += dimension(ax, (xd, H), (xd, yB), "$q_1$")
    made += dimension(ax, (xd, yB), (xd, yC), r"$\overline{BC} = l - q_3$  (19)")
    made += dimension(ax, (xd, yC), (xd, yD), "$q_2$")
    made += dimension(ax, (xd, yD), (xd, 0.0), "$y_2$")
    made.append(ax.text(L + 1.3, H + 1.1, r"$y_2 = H - q_1 - \overline{BC} - q_2$  (18)", ha="right",
                        va="center", fontsize=10.5))
    made.append(ax.text(-2.3, -0.3, "not to scale: $q_1$, $q_2$, $q_3$ exaggerated", ha="left",
                        va="top", fontsize=8.5, color="0.4"))
    _finish(ax, (-2.4, L + 1.6), (-0.75, H + 1.45))
    return made


# -- the animation -------------------------------------------------------------------
class ModelAnimation:
    """The three-mass model moving with a solution, at an exaggerated scale.

    Positions are reference + scale·displacement, with the absolute
    displacements of the paper's kinematics (see the module docstring):
    m1 down by q1; m3 by ±q3 − q1; m2 down by q1 + q2 ∓ q3 (upper sign
    lifting). The elastic coordinates q1 and q2 are a few millimetres, the
    drum travel q3 is hundreds of millimetres, so q3 has its own scale.

    Parameters
    ----------
    result : Result
        A solution from :func:`crane.numerics.solvers.solve` (paper's model or the
        rope-loaded extension: for the latter m3 moves by ±q3 alone).
    scale : float, optional
        Drawing units per metre for q1 [1/m]; default: the largest |q1| is
        drawn as 0.45 units (about a box height).
    rope_scale : float, optional
        Drawing units per metre for q2 [1/m]; default ``scale``.
    travel_scale : float, optional
        Drawing units per metre for q3 [1/m]; default: the largest |q3| in
        the shown time is drawn as 0.5 units.
    t_max : float, optional
        Last time shown [s]; default the end of the run.
    frame_dt : float, optional
        Time between frames [s]; default about 240 frames.
    ax : Axes, optional
        Where to draw the model; default a new figure.
    trace : bool
        With a new figure, add q1(t) [mm] beside the model with a moving cursor.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from crane.params.parameters import CraneParameters
    >>> from crane.numerics.solvers import solve
    >>> anim = ModelAnimation(solve(CraneParameters.from_table1(), "lifting", t_end=0.5), frame_dt=0.01)
    >>> anim.n_frames
    51
    >>> _ = anim.frame(10); anim.time_text.get_text()
    '$t$ = 0.100 s'
    """

    def __init__(self, result, scale=None, rope_scale=None, travel_scale=None, t_max=None, frame_dt=None,
                 ax=None, trace=True):
        self.result = result
        t = result.t
        t_max = t[-1] if t_max is None else check_positive("t_max", t_max, "s")
        shown = np.flatnonzero(t <= t_max + 1e-12)
        dt = t[1] - t[0] if len(t) > 1 else 1.0
        if frame_dt is None:
            stride = max(1, int(np.ceil(len(shown) / 240)))
        else:
            stride = max(1, int(round(check_positive("frame_dt", frame_dt, "s") / dt)))
        self.indices = shown[::stride]
        q1, q2, q3 = result.x[0], result.x[1], result.x[2]
        peak1 = float(np.max(np.abs(q1[shown]))) or 1e-3
        peak3 = float(np.max(np.abs(q3[shown])))
        self.scale = 0.45 / peak1 if scale is None else check_positive("scale", scale, "1/m")
        self.rope_scale = self.scale if rope_scale is None else check_positive("rope_scale", rope_scale, "1/m")
        if travel_scale is None:
            self.travel_scale = 0.5 / peak3 if peak3 > 0 else 0.0
        else:
            self.travel_scale = check_positive("travel_scale", travel_scale, "1/m", allow_zero=True)
        model = result.model
        self.case = model.case
        self.up = 1.0 if self.case == "lifting" else -1.0
        self.rides_on_girder = model.kinematics[2, 0] != 0   # paper: v3 contains q̇1
        self.force = result.hoist_force
        self.force_ref = result.params.Q

        self.trace_ax = None
        made_figure = ax is None
        if ax is None:
            import matplotlib.pyplot as plt

            with plt.ioff():
                if trace:
                    fig = plt.figure(figsize=(8.8, 4.6), layout="constrained")
                    grid = fig.add_gridspec(1, 2, width_ratios=(1.0, 1.1))
                    ax = fig.add_subplot(grid[0, 0])
                    self.trace_ax = fig.add_subplot(grid[0, 1])
                else:
                    fig, ax = plt.subplots(figsize=(4.6, 5.2), layout="constrained")
        self.ax, self.fig = ax, ax.figure
        self.drawing = ThreeMassDrawing(ax, self.case, annotate=True, ghosts=True)
        for name in ("v",):  # the initial speed belongs to the still picture (Fig. 4)
            if name in self.drawing.arrows:
                self.drawing.arrows[name].set_visible(False)
                self.drawing.arrow_labels[name].set_visible(False)
        # room for the whole motion: lowest point of m2 (and its weight arrow), highest of m3
        moves = np.array([self.shifts(k) for k in self.indices])
        m3_top = M1_BOTTOM + M1_H + GAP[self.case] + M3_H
        m2_bottom = m3_top - M3_H - ROPE_DROP - ROPE_SPAN - M2_H
        low = min(m2_bottom + moves[:, 1].min() - 0.55, 0.35) - 0.55
        high = max(m3_top + moves[:, 2].max() + 1.05, ax.get_ylim()[1])
        ax.set_ylim(low, high)
        self.time_text = ax.text(-2.65, high - 0.15, "", ha="left", va="top", fontsize=12)
        self.scale_text = ax.text(-2.65, low + 0.05, self.scale_note(), ha="left", va="bottom", fontsize=8,
                                  color="0.35")
        self.cursor = self.marker = None
        if self.trace_ax is not None:
            ta = self.trace_ax
            ta.plot(t[shown], q1[shown] * MM, color=TRACE, lw=1.8, label="girder $q_1$")
            ta.axhline(result.params.q1_static * MM, color="0.5", ls="--", lw=1, label="static $q_{1st}$")
            self.cursor = ta.axvline(t[0], color=FORCE, lw=1.0)
            (self.marker,) = ta.plot([t[0]], [q1[0] * MM], "o", color=FORCE, ms=6)
            ta.set_xlabel("Time $t$ [s]")
            ta.set_ylabel("Girder deflection $q_1$ [mm]")
            ta.set_xlim(t[shown[0]], t[shown[-1]])
            ta.legend(loc="lower right", fontsize=9)
            ta.grid(alpha=0.3)
        self.frame(0)
        if self.fig.get_layout_engine() is not None and made_figure:
            # lay out once: a frame moves artists, not axes (halves the draw time)
            freeze_layout(self.fig)

    def scale_note(self):
        """The scales in words: how much q1, q2 and q3 are exaggerated relative to each other."""
        if self.rope_scale == self.scale:
            text = "$q_1$, $q_2$ exaggerated alike"
        else:
            text = f"$q_2$ exaggerated {self.rope_scale / self.scale:.3g}× more than $q_1$"
        if self.travel_scale > 0:
            text += f"; $q_3$ drawn {self.scale / self.travel_scale:.3g}× smaller than $q_1$"
        return text + "\ndashed: the bodies at $q = 0$"

    @property
    def n_frames(self):
        """Number of frames."""
        return len(self.indices)

    def shifts(self, k):
        """Shifts of m1, m2, m3 and of the rope's crossbar [drawing units, up positive] at sample ``k``.

        m1 moves down by q1 and m2 down by q1 + q2 ∓ q3 (both variants). In
        the paper's model m3 rides on the girder (lifting: up by q3 − q1;
        lowering: down by q1 + q3); in the rope-loaded extension it moves by
        ±q3 alone. The crossbar, where the rope spring begins, is q2 above
        the load's path, so the spring always shows q2.
        """
        q1, q2, q3 = self.result.x[:3, k]
        s1, s2, s3 = self.scale * q1, self.rope_scale * q2, self.travel_scale * q3
        shift2 = -s1 - s2 + self.up * s3
        shift3 = self.up * s3 - (s1 if self.rides_on_girder else 0.0)
        return -s1, shift2, shift3, shift2 + s2

    def frame(self, i):
        """Draw frame ``i`` (0 <= i < n_frames); returns the artists it changed."""
        i = int(np.clip(i, 0, self.n_frames - 1))
        k = self.indices[i]
        shift1, shift2, shift3, cross = self.shifts(k)
        self.drawing.place(shift1, shift2, shift3, force_ratio=self.force[k] / self.force_ref,
                           cross_shift=cross)
        t = self.result.t[k]
        force = "F_p" if self.case == "lifting" else "F_k"
        self.time_text.set_text(f"$t$ = {t:.3f} s")
        self.drawing.arrow_labels["F"].set_text(f"${force}$ = {self.force[k] * KN:.2f} kN")
        changed = [*self.drawing.artists, self.time_text]
        if self.cursor is not None:
            self.cursor.set_xdata([t, t])
            self.marker.set_data([t], [self.result.x[0, k] * MM])
            changed += [self.cursor, self.marker]
        self.current = i
        return changed

    def animation(self, interval_ms=50, **kwargs):
        """A :class:`matplotlib.animation.FuncAnimation` over all frames.

        Keep a reference to it while it plays; save it with
        ``anim.animation().save("lifting.gif", writer="pillow")``.
        """
        return FuncAnimation(self.fig, self.frame, frames=range(self.n_frames), interval=interval_ms,
                             blit=False, **kwargs)
