"""The paper's study (Reddy and Ghosal): the controllers' chaos maps (Fig. 2, 4), the Lyapunov
spectra of Fig. 3 and 5, the claims report and the main job (`make figures`).

It is one user of the library: it imports only the public API (`import robochaos`), and the
appendix audit (robochaos.audit) beside it.
"""
