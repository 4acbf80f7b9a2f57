"""The command line, ``python -m crane`` (simulate, params, standards, figures, bench), the top
layer."""
