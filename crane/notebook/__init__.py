"""The notebooks' interactive figures and widgets (ipywidgets, ipympl): sliders, readouts,
export bars, explorers. Holds widgets and figures only; the numbers come from the layers
below."""
