"""The model animation in a notebook: a player (Play button and time slider) for
:class:`crane.figures.schematics.ModelAnimation`."""
from IPython.display import display
import ipywidgets as W

from crane.figures.plotting import screen_figure
from crane.notebook.static import FigureBox


def animation_player(anim, interval_ms=60):
    """Play and a time slider for a :class:`crane.figures.schematics.ModelAnimation`, and its figure.

    The slider is the time t [s] of the frame shown (step: the animation's frame step), so that
    "the first 0.05 s" is read off it; Play counts the frames and moves the slider (linked in
    the kernel, which draws each frame with the animation's ``frame(i)``: the frame nearest to
    the slider's time).

    Works with ipympl in JupyterLab and in Voila; with the inline backend
    the figure is re-shown in an Output widget.
    """
    import numpy as np

    times = np.asarray(anim.result.t)[np.asarray(anim.indices)]
    step = float(times[1] - times[0]) if len(times) > 1 else 1.0
    play = W.Play(min=0, max=anim.n_frames - 1, step=1, interval=interval_ms, value=0,
                  description="play")
    slider = W.FloatSlider(min=float(times[0]), max=float(times[-1]), step=step, value=float(times[0]),
                           description="time t [s]", readout_format=".3f", continuous_update=True,
                           style={"description_width": "5em"}, layout=W.Layout(width="28em"))

    def nearest(t):
        return int(np.argmin(np.abs(times - t)))

    def from_play(change):
        if nearest(slider.value) != change["new"]:  # else the slider already shows this frame
            slider.value = float(times[change["new"]])

    play.observe(from_play, names="value")
    if isinstance(anim.fig.canvas, W.DOMWidget):
        canvas = anim.fig.canvas
        screen_figure(anim.fig)

        def show(change):
            i = nearest(change["new"])
            anim.frame(i)
            anim.fig.canvas.draw_idle()
            play.value = i
    else:
        canvas = W.Output()
        with canvas:
            display(anim.fig)

        def show(change):
            i = nearest(change["new"])
            anim.frame(i)
            play.value = i
            with canvas:
                canvas.clear_output(wait=True)
                display(anim.fig)

    slider.observe(show, names="value")
    anim.play, anim.slider, anim.slider_times = play, slider, times
    # displayed with a picture of the first frame for a viewer without a kernel (crane.notebook.static)
    return FigureBox([W.HBox([play, slider]), canvas])
