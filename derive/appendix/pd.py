"""The PD appendix as printed: terms in eq. 17 (first order) and in eq. 24-25 (the J, L, R, S terms).

Transcribed from ../shared/paper/reddy-ghosal-2R-chaos.txt, Appendix, "Terms in (17)" and
"Terms in (24, 25)", typos kept; where the text can be read two ways both readings are here.
"""

import sympy as sp

from .printed import Printed, sym

P1, P2, P3, Kpn, Kvn, Af1, Af2 = sym("P1 P2 P3 Kpn Kvn Af1 Af2")
w1, w2, c21, c22, F1, F2, Ef, E1, E2 = sym("omega1 omega2 c21 c22 F1 F2 E_f E1 E2")
Lq1, Lq2, Lq3 = sym("Lq1 Lq2 Lq3")
half = sp.Rational(1, 2)
M11, M12 = P1 + 1 + P2 * (1 + 2 * P3), 1 + P2 * P3  # the (1,1) and (1,2) inertia at rest, eq. 16

A17 = "appendix, terms in (17)"
A24 = "appendix, terms in (24, 25)"


def _omega(sign):
    return {
        "1/(2 Lq3)": sp.sqrt(Kpn * (Lq2 + sign * sp.sqrt(Lq1)) / (2 * Lq3)),
        "(1/2) Lq3": sp.sqrt(Lq3 / 2 * Kpn * (Lq2 + sign * sp.sqrt(Lq1))),
    }


FIRST_ORDER = [
    Printed(
        "Lq2",
        A17,
        r"L_{q2} = 2 + P_1 + P_2 + 2P_2P_3",
        {"as printed": 2 + P1 + P2 + 2 * P2 * P3},
        compare="Lq2/Kpn",
        note="the paper factors Kpn out of the characteristic polynomial",
    ),
    Printed("Lq3", A17, r"L_{q3} = P_1 + P_2 - P_2^2P_3^2", {"as printed": P1 + P2 - P2**2 * P3**2}),
    Printed(
        "Lq1",
        A17,
        r"L_{q1} = 4 + 4P_2P_3(P_1 + 2) + (P_1 + P_2)^2 + 4P_2^2P_3(1 + 2P_3)",
        {"as printed": 4 + 4 * P2 * P3 * (P1 + 2) + (P1 + P2) ** 2 + 4 * P2**2 * P3 * (1 + 2 * P3)},
        compare="Lq1/Kpn**2",
        note="the paper factors Kpn out of the characteristic polynomial",
    ),
    Printed("omega1", A17, r"\omega_i = \sqrt{1/2L_{q3}(K_{pn}(L_{q2} \pm \sqrt{L_{q1}}))}, + sign", _omega(1)),
    Printed("omega2", A17, r"\omega_i = \sqrt{1/2L_{q3}(K_{pn}(L_{q2} \pm \sqrt{L_{q1}}))}, - sign", _omega(-1)),
    Printed(
        "E_f",
        A24,
        r"E_f = (K_{pn} - 1)(K_{pn} - (P_1 + 1 + P_2 + 2P_2P_3)) - (1 + P_2P_3)^2",
        {"as printed": (Kpn - 1) * (Kpn - (P1 + 1 + P2 + 2 * P2 * P3)) - (1 + P2 * P3) ** 2},
    ),
    Printed(
        "F1",
        A24,
        r"F_1 = \frac{(K_{pn} - 1)A_{f1} + (1 + P_2P_3)A_{f2}}{E_f}",
        {"as printed": ((Kpn - 1) * Af1 + (1 + P2 * P3) * Af2) / Ef},
    ),
    Printed(
        "F2",
        A24,
        r"F_2 = \frac{(1 + P_2P_3)A_{f1} + (K_{pn} - P_1 - 1 - P_2 - 2P_2P_3)A_{f2}}{E_f}",
        {"as printed": ((1 + P2 * P3) * Af1 + (Kpn - P1 - 1 - P2 - 2 * P2 * P3) * Af2) / Ef},
    ),
    Printed(
        "c21",
        A24,
        r"c_{21} = \frac{K_{pn} - \omega_1^2}{(1 + P_2P_3)\omega_1^2}",
        {"as printed": (Kpn - w1**2) / ((1 + P2 * P3) * w1**2)},
        note="the mode shape theta2/theta1 of mode 1",
    ),
    Printed(
        "c22",
        A24,
        r"c_{22} = \frac{K_{pn} - \omega_2^2}{(1 + P_2P_3)\omega_2^2}",
        {"as printed": (Kpn - w2**2) / ((1 + P2 * P3) * w2**2)},
        note="the mode shape theta2/theta1 of mode 2",
    ),
]

R11, R13, R14, R21, R23, R24 = sym("R11 R13 R14 R21 R23 R24")
R121, R122, R123, R124, R221, R222, R223, R224 = sym("R121 R122 R123 R124 R221 R222 R223 R224")
S11, S13, S21, S23 = sym("S11 S13 S21 S23")
S121, S122, S123, S124, S221, S222, S223, S224 = sym("S121 S122 S123 S124 S221 S222 S223 S224")
L11, L13, L14, L21, L23 = sym("L11 L13 L14 L21 L23")
L121, L122, L123, L124, L221, L222, L223, L224 = sym("L121 L122 L123 L124 L221 L222 L223 L224")
EE = E2**2 + E1**2

INTERMEDIATE = [
    Printed(
        "R11",
        A24,
        r"R_{11} = -2(P_1 + 1 + P_2(1 + 2P_3)) + (1 + P_2P_3)c_{21}",
        {"as printed": -2 * M11 + M12 * c21},
        edits={"a misplaced bracket: -2(P1 + 1 + P2(1 + 2P3) + (1 + P2P3)c21)": -2 * (M11 + M12 * c21)},
    ),
    Printed("R21", A24, r"R_{21} = -2(1 + P_2P_3 + c_{21})", {"as printed": -2 * (M12 + c21)}),
    Printed(
        "S11",
        A24,
        r"S_{11} = -2(P_1 + 1 + P_2(1 + 2P_3)) + (1 + P_2P_3)c_{22}",
        {"as printed": -2 * M11 + M12 * c22},
        edits={"a misplaced bracket: -2(P1 + 1 + P2(1 + 2P3) + (1 + P2P3)c22)": -2 * (M11 + M12 * c22)},
    ),
    Printed("S21", A24, r"S_{21} = -2(1 + P_2P_3 + c_{22})", {"as printed": -2 * (M12 + c22)}),
    Printed("R121", A24, r"R_{121} = -K_{vn}\omega_1", {"as printed": -Kvn * w1}),
    Printed("R221", A24, r"R_{221} = -K_{vn}\omega_1c_{21}", {"as printed": -Kvn * w1 * c21}),
    Printed("S121", A24, r"S_{121} = -K_{vn}\omega_2", {"as printed": -Kvn * w2}),
    Printed("S221", A24, r"S_{221} = -K_{vn}\omega_2c_{22}", {"as printed": -Kvn * w2 * c22}),
    Printed(
        "R122",
        A24,
        r"R_{122} = -P_2P_3F_2^2\omega_1^2(2 + c_{21})(E_2^2 + E_1^2)",
        {"as printed": -P2 * P3 * F2**2 * w1**2 * (2 + c21) * EE},
    ),
    Printed(
        "R222",
        A24,
        r"R_{222} = -P_2P_3(E_2^2 + E_1^2)(c_{21}F_1(2F_1 + F_2) + F_2(c_{21}F_1 + F_2\omega_1^2))",
        {"as printed": -P2 * P3 * EE * (c21 * F1 * (2 * F1 + F2) + F2 * (c21 * F1 + F2 * w1**2))},
    ),
    Printed(
        "S122",
        A24,
        r"S_{122} = -P_2P_3F_2^2\omega_2^2(2 + c_{22})(E_2^2 + E_1^2)",
        {"as printed": -P2 * P3 * F2**2 * w2**2 * (2 + c22) * EE},
    ),
    Printed(
        "S222",
        A24,
        r"S_{222} = -P_2P_3(E_2^2 + E_1^2)(c_{22}F_1(2F_1 + F_2) + F_2(c_{22}F_1 + F_2\omega_2^2))",
        {"as printed": -P2 * P3 * EE * (c22 * F1 * (2 * F1 + F2) + F2 * (c22 * F1 + F2 * w2**2))},
    ),
    Printed(
        "R123",
        A24,
        r"R_{123} = (1/2)(-P_2P_3c_{21}^2\omega_1^2(2 + c_{21}))",
        {"as printed": half * (-P2 * P3 * c21**2 * w1**2 * (2 + c21))},
    ),
    Printed(
        "R223",
        A24,
        r"R_{223} = (1/2)(-P_2P_3c_{21}\omega_1^2(2 + 3c_{21}))",
        {"as printed": half * (-P2 * P3 * c21 * w1**2 * (2 + 3 * c21))},
    ),
    Printed(
        "S123",
        A24,
        r"S_{123} = -P_2P_3c_{21}^2\omega_2^2(2 + c_{22})",
        {"as printed": -P2 * P3 * c21**2 * w2**2 * (2 + c22)},
    ),
    Printed(
        "S223",
        A24,
        r"S_{223} = -P_2P_3(c_{22}\omega_1^2(2 + c_{21}) + c_{21}(c_{21}\omega_2^2 + c_{22}\omega_1^2))",
        {"as printed": -P2 * P3 * (c22 * w1**2 * (2 + c21) + c21 * (c21 * w2**2 + c22 * w1**2))},
    ),
    Printed(
        "R124",
        A24,
        r"R_{124} = -P_2P_3c_{22}^2\omega_1^2(2 + c_{21})",
        {"as printed": -P2 * P3 * c22**2 * w1**2 * (2 + c21)},
    ),
    Printed(
        "R224",
        A24,
        r"R_{224} = -P_2P_3(c_{21}\omega_2^2(2 + c_{22}) + c_{22}(c_{21}\omega_2^2 + c_{22}\omega_1^2))",
        {"as printed": -P2 * P3 * (c21 * w2**2 * (2 + c22) + c22 * (c21 * w2**2 + c22 * w1**2))},
    ),
    Printed(
        "S124",
        A24,
        r"S_{124} = -(1/2)(P_2P_3c_{22}^2\omega_2^2(2 + c_{22}))",
        {"as printed": -half * (P2 * P3 * c22**2 * w2**2 * (2 + c22))},
    ),
    Printed(
        "S224",
        A24,
        r"S_{224} = -(1/2)(P_2P_3c_{22}\omega_2^2(2 + 3c_{22}))",
        {"as printed": -half * (P2 * P3 * c22 * w2**2 * (2 + 3 * c22))},
    ),
    Printed(
        "R13",
        A24,
        r"R_{13} = -P_2P_3(\omega_2 + 2)\left(\frac{F_2^2(2 + c_{22})\omega_2}{2} + c_{22}F_2(2F_1 + F_2)\right)",
        {"as printed": -P2 * P3 * (w2 + 2) * (F2**2 * (2 + c22) * w2 / 2 + c22 * F2 * (2 * F1 + F2))},
    ),
    Printed(
        "R23",
        A24,
        r"R_{23} = P_2P_3\left(\frac{F_1c_{22}(2F_1 - F_2)}{2} + F_2(2F_1\omega_2 - \frac{c_{22}F_1 + F_2\omega_2^2}{2})\right)",
        {"as printed": P2 * P3 * (F1 * c22 * (2 * F1 - F2) / 2 + F2 * (2 * F1 * w2 - (c22 * F1 + F2 * w2**2) / 2))},
    ),
    Printed(
        "S13",
        A24,
        r"S_{13} = P_2P_3(\omega_1 - 2)\left(\frac{-F_2^2(2 + c_{21})\omega_1}{2} + c_{21}F_2(2F_1 + F_2)\right)",
        {"as printed": P2 * P3 * (w1 - 2) * (-(F2**2) * (2 + c21) * w1 / 2 + c21 * F2 * (2 * F1 + F2))},
    ),
    Printed(
        "S23",
        A24,
        r"S_{23} = P_2P_3\left(\frac{F_1c_{21}(2F_1 - F_2)}{2} - F_2(2F_1\omega_1 + \frac{c_{21}F_1 + F_2\omega_1^2}{2})\right)",
        {"as printed": P2 * P3 * (F1 * c21 * (2 * F1 - F2) / 2 - F2 * (2 * F1 * w1 + (c21 * F1 + F2 * w1**2) / 2))},
    ),
    Printed(
        "R14",
        A24,
        r"R_{14} = (1/2)(-3P_2P_3F_2^2(2F_1 + F_2))",
        {"as printed": half * (-3 * P2 * P3 * F2**2 * (2 * F1 + F2))},
    ),
    Printed(
        "R24",
        A24,
        r"R_{24} = (1/2)(-P_2P_3F_1F_2(2F_1 - F_2))",
        {"as printed": half * (-P2 * P3 * F1 * F2 * (2 * F1 - F2))},
    ),
]


def _L1(R1, R2):
    return R1 * (Kpn - w1**2) + R2 * (1 + P2 * P3) * w1**2


def _L2(S1, S2):
    return S1 * (Kpn - w2**2) + S2 * (1 + P2 * P3) * w2**2


_L1_TEXT = r"L_{1j} = R_{1j}(K_{pn} - \omega_1^2) + R_{2j}(1 + P_2P_3)\omega_1^2 \quad \forall i = 1, 3, 4"
_L12_TEXT = r"L_{12j} = R_{12j}(K_{pn} - \omega_1^2) + R_{22j}(1 + P_2P_3)\omega_1^2 \quad \forall i = 1, \dots, 4"
_L2_TEXT = r"L_{2j} = S_{2j}(K_{pn} - \omega_2^2) + S_{2j}(1 + P_2P_3)\omega_2^2 \quad \forall i = 1, 3"
_L22_TEXT = r"L_{22j} = S_{12j}(K_{pn} - \omega_2^2) + S_{22j}(1 + P_2P_3)\omega_2^2 \quad \forall i = 1, \dots, 4"

PROJECTIONS = [
    Printed("L11", A24, _L1_TEXT, {"as printed": _L1(R11, R21)}),
    Printed("L13", A24, _L1_TEXT, {"as printed": _L1(R13, R23)}),
    Printed("L14", A24, _L1_TEXT, {"as printed": _L1(R14, R24)}),
    *[Printed(f"L12{k}", A24, _L12_TEXT, {"as printed": _L1(sym(f"R12{k}"), sym(f"R22{k}"))}) for k in range(1, 5)],
    Printed(
        "L21",
        A24,
        _L2_TEXT,
        {"as printed": _L2(S21, S21), "S1j in the first term": _L2(S11, S21)},
        note="printed with S_{2j} in both terms",
    ),
    Printed(
        "L23",
        A24,
        _L2_TEXT,
        {"as printed": _L2(S23, S23), "S1j in the first term": _L2(S13, S23)},
        note="printed with S_{2j} in both terms",
    ),
    *[Printed(f"L22{k}", A24, _L22_TEXT, {"as printed": _L2(sym(f"S12{k}"), sym(f"S22{k}"))}) for k in range(1, 5)],
]

_J1_TEXT = r"J_{12k} = (1/\omega_1 L_{11})L_{12k}, J_{1k} = (1/\omega_1 L_{11})L_{1k}"
_J2_TEXT = r"J_{22k} = (1/\omega_2 L_{21})L_{22k}, J_{23} = (1/\omega_2 L_{21})L_{23}"
# eq. 24-25 and eq. 27 say what the J multiply: A1(-J121 + i J122 + ...), A2 (-J131 + i J132) e^{2 i sigma1 T1}
# in eq. 24, but J13 (-2 E1 E2 z + (E2^2 - E1^2) w) in eq. 27, i.e. i J13 (i E1 + E2)^2 A2 e^{2 i sigma1 T1};
# the forcing term i J14 (i E1 + E2)^3 e^{3 i sigma1 T1}. `compare` states the derivation's counterpart.
COEFFICIENTS = [
    *[Printed(f"J12{k}", A24, _J1_TEXT, {"as printed": sym(f"L12{k}") / (w1 * L11)}) for k in range(1, 5)],
    Printed(
        "J13",
        A24,
        _J1_TEXT,
        {"as printed": L13 / (w1 * L11)},
        compare="(-J131 + I*J132)/(I*(I*E1 + E2)**2)",
        note="eq. 24 writes this term A2(-J131 + i J132), eq. 27 J13 (E-terms): the derivation's A2 coefficient "
        "divided by i (i E1 + E2)^2",
    ),
    Printed(
        "J14",
        A24,
        _J1_TEXT,
        {"as printed": L14 / (w1 * L11)},
        compare="(-J14r + I*J14)/(I*(I*E1 + E2)**3)",
        note="eq. 24 writes the forcing term i J14 (i E1 + E2)^3: the derivation's coefficient divided by "
        "i (i E1 + E2)^3",
    ),
    *[Printed(f"J22{k}", A24, _J2_TEXT, {"as printed": sym(f"L22{k}") / (w2 * L21)}) for k in range(1, 5)],
    Printed(
        "J23",
        A24,
        _J2_TEXT,
        {"as printed": L23 / (w2 * L21)},
        compare="(-J231 + I*J232)/(I*(-I*E1 + E2)**2)",
        note="eq. 25 writes A1(-J231 + i J232) e^{-2 i sigma1 T1}, eq. 27 J23 (E-terms): the derivation's A1 "
        "coefficient divided by i (-i E1 + E2)^2",
    ),
]

FORMULAS = FIRST_ORDER + INTERMEDIATE + PROJECTIONS + COEFFICIENTS

# Names eq. 24-26 use that the appendix never defines.
UNDEFINED = {
    "J131": "eq. 24",
    "J132": "eq. 24",
    "J231": "eq. 25",
    "J232": "eq. 25",
    "J151": "eq. 26",
    "J152": "eq. 26",
}

x, y, z, w = sym("x y z w")
J121, J122, J123, J124, J13, J14 = sym("J121 J122 J123 J124 J13 J14")
J221, J222, J223, J224, J23 = sym("J221 J222 J223 J224 J23")
sigma1 = sym("sigma1")
_r1, _r2 = x**2 + y**2, z**2 + w**2
# eq. 27 as printed, in the frame x + i y = a1 exp(i delta), z + i w = a2 exp(i (delta - gamma)),
# delta = 3 sigma1 T1 - b1, gamma = 2 sigma1 T1 + b2 - b1
SLOW_FLOW_TEXT = r"""x' = -J_{121}x - (3\sigma_1 - J_{122})y + y(J_{123}(x^2 + y^2) + J_{124}(z^2 + w^2)) + J_{13}(-2E_1 E_2 z + (E_2^2 - E_1^2)w) - J_{14}E_1(3E_2^2 - E_1^2)
y' = -J_{121}y + (3\sigma_1 - J_{122})x - x(J_{123}(x^2 + y^2) + J_{124}(z^2 + w^2)) + J_{13}(-2E_1 E_2 w - (E_2^2 - E_1^2)z) - J_{14}E_2(E_2^2 - 3E_1^2)
z' = -J_{221}z - (\sigma_1 - J_{222})w + w(J_{223}(x^2 + y^2) + J_{224}(z^2 + w^2)) + J_{23}(2E_1 E_2 x + (E_2^2 - E_1^2)y)
w' = -J_{221}w + (\sigma_1 - J_{222})z - z(J_{223}(x^2 + y^2) + J_{224}(z^2 + w^2)) + J_{23}(2E_1 E_2 y - (E_2^2 - E_1^2)x)"""
SLOW_FLOW = (
    -J121 * x
    - (3 * sigma1 - J122) * y
    + y * (J123 * _r1 + J124 * _r2)
    + J13 * (-2 * E1 * E2 * z + (E2**2 - E1**2) * w)
    - J14 * E1 * (3 * E2**2 - E1**2),
    -J121 * y
    + (3 * sigma1 - J122) * x
    - x * (J123 * _r1 + J124 * _r2)
    + J13 * (-2 * E1 * E2 * w - (E2**2 - E1**2) * z)
    - J14 * E2 * (E2**2 - 3 * E1**2),
    -J221 * z - (sigma1 - J222) * w + w * (J223 * _r1 + J224 * _r2) + J23 * (2 * E1 * E2 * x + (E2**2 - E1**2) * y),
    -J221 * w + (sigma1 - J222) * z - z * (J223 * _r1 + J224 * _r2) + J23 * (2 * E1 * E2 * y - (E2**2 - E1**2) * x),
)

a1, b1, a2, b2, gamma, delta = sym("a1 b1 a2 b2 gamma delta")
J131, J132, J151, J152, J231, J232 = sym("J131 J132 J151 J152 J231 J232")
# eq. 26 as printed: A_n = a_n e^{i b_n}, delta = 3 sigma1 T1 - b1, gamma = 2 sigma1 T1 + b2 - b1
POLAR_TEXT = r"""a_1' = -J_{121}a_1 + a_2(-J_{131}\cos\gamma - J_{132}\sin\gamma) - J_{151}\cos\delta - J_{152}\sin\delta
b_1' = J_{122} + J_{123}a_1^2 + J_{124}a_2^2 + \frac{a_2(-J_{131}\sin\gamma + J_{132}\cos\gamma)}{a_1} + \frac{-J_{151}\sin\delta + J_{152}\cos\delta}{a_1}
a_2' = -J_{221}a_2 + a_1(-J_{231}\cos\gamma + J_{232}\sin\gamma)
b_2' = J_{222} + J_{223}a_1^2 + J_{224}a_2^2 + \frac{a_1(J_{231}\sin\gamma + J_{232}\cos\gamma)}{a_2}"""
POLAR = (
    -J121 * a1 + a2 * (-J131 * sp.cos(gamma) - J132 * sp.sin(gamma)) - J151 * sp.cos(delta) - J152 * sp.sin(delta),
    J122
    + J123 * a1**2
    + J124 * a2**2
    + a2 * (-J131 * sp.sin(gamma) + J132 * sp.cos(gamma)) / a1
    + (-J151 * sp.sin(delta) + J152 * sp.cos(delta)) / a1,
    -J221 * a2 + a1 * (-J231 * sp.cos(gamma) + J232 * sp.sin(gamma)),
    J222 + J223 * a1**2 + J224 * a2**2 + a1 * (J231 * sp.sin(gamma) + J232 * sp.cos(gamma)) / a2,
)
