"""robochaos: where feedback-controlled robots stop tracking and turn chaotic.

derive/ (sympy) -> templates/ (Jinja) -> generated/ (committed kernels) -> runtime/ (numerics).
"""
__version__ = "0.1.0"
