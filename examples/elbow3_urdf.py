"""A three-joint elbow arm read from its URDF file (examples/elbow3.urdf: waist, shoulder and
elbow, a tool fixed to the forearm), under gravity and PD control (gravity not compensated),
asked to swing fast and wide: at the defaults (Omega = 6 rad/s, Kp 60, Kv 0.5 on every joint)
its tracking is chaotic (largest exponent about 2.3 per second); at Kv 6 it settles on a
stable period-1 orbit.

    robochaos lyap --system examples/elbow3_urdf.py --t-end 400 --transient 100
    robochaos map --system examples/elbow3_urdf.py --axis Kv2=0.5:6:6 --axis Omega=3:10:8 --plot elbow3.png
"""

from pathlib import Path

from robochaos.derive.arms import arm_system
from robochaos.derive.urdf import urdf_arm

arm = urdf_arm(Path(__file__).with_name("elbow3.urdf"), gravity=(0, 0, -9.81))
system = arm_system(
    arm,
    "elbow3",
    gains=(60.0, 0.5),
    amplitudes=(1.5, 1.2, 1.5),
    frequency=6.0,
    description="elbow arm from examples/elbow3.urdf (joints " + ", ".join(arm.joint_names) + ") under PD control",
)
