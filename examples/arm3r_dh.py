"""A planar 3R arm from its DH table (modified convention: frame i at joint i), the numbers of
examples/robot3r.py, under computed-torque control whose model misjudges link 2's mass by a
relative error e_m2 (a parameter), with viscous and Coulomb friction at the joints.

    robochaos lyap --system examples/arm3r_dh.py --param e_m2=-0.5 --t-end 600 --transient 100
    robochaos map --system examples/arm3r_dh.py --axis e_m2=-0.9:0.5:8 --axis Kv1=0.5:4:4 --plot arm3r.png
"""

import sympy as sp

from robochaos.derive.arms import Friction, Link, SerialArm, arm_system
from robochaos.derive.system import Parameter

m2 = sp.Symbol("m2", positive=True)
arm = SerialArm(
    [
        Link(a=0.0, mass=20.15, com=(0.18, 0, 0), inertia=(0, 0, 6.3, 0, 0, 0)),
        Link(a=0.5, mass=m2, com=(0.26, 0, 0), inertia=(0, 0, 1.64, 0, 0, 0)),
        Link(a=0.4, mass=4.0, com=(0.15, 0, 0), inertia=(0, 0, 0.5, 0, 0, 0)),
    ],
    "modified",
)
system = arm_system(
    arm,
    "arm3r_dh",
    [Parameter(m2, 8.25, "mass of link 2 (kg)", 0, "a mass is positive", "kg")],
    controller="computed_torque",
    mismatch=[m2],
    gains=(4.0, 1.0),
    amplitudes=(0.5, 0.3, 0.2),
    friction=Friction(viscous=0.1, coulomb=0.5, eps=1e-2),
)
