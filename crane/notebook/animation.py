"""The model animation in a notebook: a player (Play button and frame slider) for
:class:`crane.figures.schematics.ModelAnimation`."""
from IPython.display import display
import ipywidgets as W

from crane.figures.plotting import screen_figure
from crane.notebook.static import FigureBox


def animation_player(anim, interval_ms=60):
    """Play and a frame slider for a :class:`crane.figures.schematics.ModelAnimation`, and its figure.

    The two widgets are linked in the browser (``jslink``); each frame is drawn
    by the animation's ``frame(i)``.

    Works with ipympl in JupyterLab and in Voila; with the inline backend
    the figure is re-shown in an Output widget.
    """
    play = W.Play(min=0, max=anim.n_frames - 1, step=1, interval=interval_ms, value=0,
                  description="play")
    slider = W.IntSlider(min=0, max=anim.n_frames - 1, value=0, description="frame",
                         continuous_update=True, layout=W.Layout(width="28em"))
    W.jslink((play, "value"), (slider, "value"))
    if isinstance(anim.fig.canvas, W.DOMWidget):
        canvas = anim.fig.canvas
        screen_figure(anim.fig)

        def show(change):
            anim.frame(change["new"])
            anim.fig.canvas.draw_idle()
    else:
        canvas = W.Output()
        with canvas:
            display(anim.fig)

        def show(change):
            anim.frame(change["new"])
            with canvas:
                canvas.clear_output(wait=True)
                display(anim.fig)

    slider.observe(show, names="value")
    anim.play, anim.slider = play, slider
    # displayed with a picture of the first frame for a viewer without a kernel (crane.notebook.static)
    return FigureBox([W.HBox([play, slider]), canvas])
