"""The audit of the paper's appendix (issue 4): every printed formula against the derivation.

It reads both sides (derive/appendix for the printed formulas, the multiple-scales engine and the
compiled kernels for the derived ones), so it sits after runtime in the data flow.
"""
