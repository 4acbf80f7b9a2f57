"""Parameters and data, the bottom layer: the parameter set in SI (Table 1 of the paper), its
units, the workbook's errors and the slider rules. Imports nothing of crane."""
