"""Figures: Matplotlib plotting helpers, the report figures, the schematics of Figs. 1-4 and
safe exports. No widgets."""
