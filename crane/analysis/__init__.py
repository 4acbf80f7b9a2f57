"""Analysis: natural frequencies, girder stress, the standards' dynamic factors and what the
notebooks compute from solutions. No plotting, no widgets."""
