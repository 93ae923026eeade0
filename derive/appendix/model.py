"""The model-based (computed torque) appendix as printed: "Terms in equation (28)".

Transcribed from ../shared/paper/reddy-ghosal-2R-chaos.txt, typos kept. This part of the text is
broken over many lines; where an operator or a bracket is missing both readings are kept. The
paper writes C21, C22 here for c21, c22; mode 1's row terms are Q, mode 2's R (the PD part's R, S).
"""

import sympy as sp

from ..models import model_based as mbm
from .printed import Printed, sym

P1, P2, P3, Kpn, Kvn, Af1, Af2 = sym("P1 P2 P3 Kpn Kvn Af1 Af2")
a1, a2, a3 = mbm.alpha1, mbm.alpha2, mbm.alpha3
w1, w2, c21, c22, F1, F2, Ef, E1, E2 = sym("omega1 omega2 c21 c22 F1 F2 E_f E1 E2")
Lq1, Lq2, Lq3 = sym("Lq1 Lq2 Lq3")
D11, D12, D21, D22 = sym("D11 D12 D21 D22")
half = sp.Rational(1, 2)
M11, M12 = P1 + 1 + P2 * (1 + 2 * P3), 1 + P2 * P3
EE = E2**2 + E1**2
P23 = P2 * P3
A28 = "appendix, terms in (28)"

_LQ2_HEAD = P1**2 * a3**2
_LQ2_TAIL = (
    -2 * P1 * P2 * a3**2
    - 2 * P1 * a1 * a3
    + 4 * P2**2 * P3**2 * a1 * a3
    - 4 * P2**2 * P3**2 * a3**2
    - 4 * P2**2 * P3 * a2 * a3
    + 4 * P1 * a2**2
    + P2**2 * a3**2
    + 4 * P2 * P3 * a2 * (a3 - a1)
    - 2 * P2 * a1 * a3
    + 4 * P2 * a2**2
    + 2 * P2 * a3**2
    + a1**2
    - 2 * a1 * a3
    + a3**2
)
_LQ2_MID = 4 * P1 * P2 * P3 * a2 * a3

FIRST_ORDER = [
    Printed(
        "Lq1",
        A28,
        r"L_{q1} = \alpha_1 + \alpha_3 (P_1 + P_2 - 1) - 2P_2 P_3 \alpha_2",
        {"as printed": a1 + a3 * (P1 + P2 - 1) - 2 * P23 * a2},
        compare="Lq2/Kpn",
        note="the model-based Lq1 plays the role of the PD part's Lq2 (the linear coefficient)",
    ),
    Printed(
        "Lq2",
        A28,
        r"L_{q2} = P_1^2 \alpha_3^2 4P_1 P_2 P_3 \alpha_2 \alpha_3 - 2P_1 P_2 \alpha_3^2 - \ldots + \alpha_3^2",
        {"a missing +": _LQ2_HEAD + _LQ2_MID + _LQ2_TAIL, "a missing -": _LQ2_HEAD - _LQ2_MID + _LQ2_TAIL},
        edits={
            "a missing -, the sign of 2 P1 P2 alpha3^2, and 2 P1 alpha3^2 printed in Lq3 instead": _LQ2_HEAD
            - _LQ2_MID
            + _LQ2_TAIL
            + 4 * P1 * P2 * a3**2
            + 2 * P1 * a3**2
        },
        compare="Lq1/Kpn**2",
        note="an operator is missing after P_1^2 alpha_3^2; the discriminant",
    ),
    Printed(
        "Lq3",
        A28,
        r"L_{q3} = P_1 + P_2 - P_2^2 P_3^2 + 2P_1 \alpha_3^2",
        {"as printed": P1 + P2 - P2**2 * P3**2 + 2 * P1 * a3**2},
        edits={"a spurious term 2 P1 alpha3^2 (it belongs in Lq2)": P1 + P2 - P2**2 * P3**2},
    ),
    Printed(
        "omega1",
        A28,
        r"\omega_1 = \sqrt{\frac{K_{pn}(L_{q1} + \sqrt{L_{q2}})}{L_{q3}}}",
        {"as printed": sp.sqrt(Kpn * (Lq1 + sp.sqrt(Lq2)) / Lq3)},
        edits={"a missing factor 2: K_pn(L_q1 + sqrt(L_q2))/(2 L_q3)": sp.sqrt(Kpn * (Lq1 + sp.sqrt(Lq2)) / (2 * Lq3))},
    ),
    Printed(
        "omega2",
        A28,
        r"\omega_2 = \sqrt{\frac{K_{pn}(L_{q1} - \sqrt{L_{q2}})}{L_{q3}}}",
        {"as printed": sp.sqrt(Kpn * (Lq1 - sp.sqrt(Lq2)) / Lq3)},
        edits={"a missing factor 2: K_pn(L_q1 - sqrt(L_q2))/(2 L_q3)": sp.sqrt(Kpn * (Lq1 - sp.sqrt(Lq2)) / (2 * Lq3))},
    ),
    Printed(
        "c21",
        A28,
        r"C_{21} = \frac{\omega_1^2 (1 + P_2 P_3) - K_{pn} (\alpha_3 + \alpha_2)}{(K_{pn} \alpha_3 - \omega_1^2)}",
        {"as printed": (w1**2 * M12 - Kpn * (a3 + a2)) / (Kpn * a3 - w1**2)},
    ),
    Printed(
        "c22",
        A28,
        r"C_{22} = \frac{\omega_2^2 (1 + P_2 P_3) - K_{pn} (\alpha_3 + \alpha_2)}{(K_{pn} \alpha_3 - \omega_2^2)}",
        {"as printed": (w2**2 * M12 - Kpn * (a3 + a2)) / (Kpn * a3 - w2**2)},
    ),
    Printed(
        "E_f",
        A28,
        r"E_f = (K_{pn} \alpha_3 - 1) (K_{pn} (\alpha_1 + 2\alpha_2) - (P_1 + 1 + P_2 + 2P_2 P_3)) "
        r"- (1 + P_2 P_3 - K_{pn} (\alpha_3 + \alpha_2))^2",
        {"as printed": (Kpn * a3 - 1) * (Kpn * (a1 + 2 * a2) - (P1 + 1 + P2 + 2 * P23)) - (M12 - Kpn * (a3 + a2)) ** 2},
    ),
    Printed(
        "F1",
        A28,
        r"F_1 = \frac{1}{E_f} ((K_{pn} \alpha_3 - 1) (A_{f1} \alpha_1 + A_{f2} \alpha_3 + \alpha_2 (2A_{f1} + "
        r"A_{f2})) + (1 + P_2 P_3 - K_{pn} (\alpha_3 + \alpha_2)) (A_{f1} (\alpha_3 + \alpha_2) + A_{f2} \alpha_3))",
        {
            "as printed": (
                (Kpn * a3 - 1) * (Af1 * a1 + Af2 * a3 + a2 * (2 * Af1 + Af2))
                + (M12 - Kpn * (a3 + a2)) * (Af1 * (a3 + a2) + Af2 * a3)
            )
            / Ef
        },
    ),
    Printed(
        "F2",
        A28,
        r"F_2 = \frac{1}{E_f} ((1 + P_2 P_3 - K_{pn} (\alpha_3 + \alpha_2)) (A_{f1} \alpha_1 + A_{f2} \alpha_3 + "
        r"\alpha_2 (2A_{f1} + A_{f2})) + (K_{pn} (\alpha_1 + 2\alpha_2) - (P_1 + 1 + P_2 + 2P_2 P_3)) "
        r"(A_{f1} (\alpha_3 + \alpha_2) + A_{f2} \alpha_3))",
        {
            "as printed": (
                (M12 - Kpn * (a3 + a2)) * (Af1 * a1 + Af2 * a3 + a2 * (2 * Af1 + Af2))
                + (Kpn * (a1 + 2 * a2) - (P1 + 1 + P2 + 2 * P23)) * (Af1 * (a3 + a2) + Af2 * a3)
            )
            / Ef
        },
    ),
    Printed("E1", A28, r"E_1 = \frac{1 - K_{pn}}{2}", {"as printed": (1 - Kpn) / 2}),
    Printed("E2", A28, r"E_2 = \frac{K_{vn}}{2}", {"as printed": Kvn / 2}),
    Printed("D11", A28, r"D_{11} = K_{pn}\alpha_3 - \omega_1^2", {"as printed": Kpn * a3 - w1**2}),
    Printed("D21", A28, r"D_{21} = K_{pn}\alpha_3 - \omega_2^2", {"as printed": Kpn * a3 - w2**2}),
    Printed(
        "D12",
        A28,
        r"D_{12} = (1 + P_2P_3)\omega_1^2 - K_{pn}(\alpha_3 + \alpha_2)",
        {"as printed": M12 * w1**2 - Kpn * (a3 + a2)},
    ),
    Printed(
        "D22",
        A28,
        r"D_{22} = (1 + P_2P_3)\omega_2^2 - K_{pn}(\alpha_3 + \alpha_2)",
        {"as printed": M12 * w2**2 - Kpn * (a3 + a2)},
    ),
]

_Q122 = EE * (
    P23 * (-(F2**2) * w1**2 * (2 + c21) - 2 * c21 * F2 * (2 * F1 + F2)) + (P23 - a2) * (2 * c21 * F2 * (2 * F1 + F2))
) - 2 * a2 * c21 * E1**2 * F2 * (2 * Af1 + Af2)
_R122 = EE * (
    P23 * (-(F2**2) * w2**2 * (2 + c22) - 2 * c22 * F2 * (2 * F1 + F2)) + (P23 - a2) * (2 * c22 * F2 * (2 * F1 + F2))
) - 2 * a2 * c22 * E1**2 * F2 * (2 * Af1 + Af2)

ROWS = [
    Printed(
        "Q11", A28, r"Q_{11} = -2(P_1 + 1 + P_2(1 + 2P_3) + C_{21}(1 + P_2P_3))", {"as printed": -2 * (M11 + c21 * M12)}
    ),
    Printed("Q21", A28, r"Q_{21} = -2(1 + P_2P_3 + C_{21})", {"as printed": -2 * (M12 + c21)}),
    Printed(
        "R11", A28, r"R_{11} = -2(P_1 + 1 + P_2(1 + 2P_3) + C_{22}(1 + P_2P_3))", {"as printed": -2 * (M11 + c22 * M12)}
    ),
    Printed("R21", A28, r"R_{21} = -2(1 + P_2P_3 + C_{22})", {"as printed": -2 * (M12 + c22)}),
    Printed(
        "Q121",
        A28,
        r"Q_{121} = -K_{vn}\omega_1(\alpha_1 + (2 + C_{21})\alpha_2 + C_{21}\alpha_3)",
        {"as printed": -Kvn * w1 * (a1 + (2 + c21) * a2 + c21 * a3)},
    ),
    Printed(
        "Q221",
        A28,
        r"Q_{221} = -K_{vn}\omega_1(\alpha_3 + \alpha_2 + C_{21}\alpha_3)",
        {"as printed": -Kvn * w1 * (a3 + a2 + c21 * a3)},
    ),
    Printed(
        "R121",
        A28,
        r"R_{121} = -K_{vn}\omega_2(\alpha_1 + (2 + C_{22})\alpha_2 + C_{22}\alpha_3)",
        {"as printed": -Kvn * w2 * (a1 + (2 + c22) * a2 + c22 * a3)},
    ),
    Printed(
        "R221",
        A28,
        r"R_{221} = -K_{vn}\omega_2(\alpha_3 + \alpha_2 + C_{22}\alpha_3)",
        {"as printed": -Kvn * w2 * (a3 + a2 + c22 * a3)},
    ),
    Printed(
        "Q122",
        A28,
        r"Q_{122} = (E_2^2 + E_1^2)(P_2P_3(\ldots)) - 2\alpha_2C_{21}E_1^2F_2(2A_{f_1} + A_{f_2}) + "
        r"K_{pn}\alpha_2(2F_2^2(2 + C_{21}) + 4C_{21}F_2(2F_1 + F_2)\left(\frac{E_2^2 + E_1^2}{2}\right)",
        {
            "(E^2/2) on both terms": _Q122 + Kpn * a2 * (2 * F2**2 * (2 + c21) + 4 * c21 * F2 * (2 * F1 + F2)) * EE / 2,
            "(E^2/2) on the second term": _Q122
            + Kpn * a2 * (2 * F2**2 * (2 + c21) + 4 * c21 * F2 * (2 * F1 + F2) * EE / 2),
        },
        note="a bracket is unbalanced in the text",
    ),
    Printed(
        "R122",
        A28,
        r"R_{122} = (E_2^2 + E_1^2)(P_2P_3(-F_2^2\omega_2^2(2 + C_{22}) - \ldots)) - 2\alpha_2C_{22}E_1^2F_2(2A_{f_1} "
        r"+ A_{f_2}) + K_{pn}\alpha_2(2F_2^2(2 + C_{22}) + 4C_{22}F_2(2F_1 + F_2)) \left(\frac{E_2^2 + E_1^2}{2} \right)",
        {"as printed": _R122 + Kpn * a2 * (2 * F2**2 * (2 + c22) + 4 * c22 * F2 * (2 * F1 + F2)) * EE / 2},
    ),
    Printed(
        "Q222",
        A28,
        r"Q_{222} = -2\alpha_2C_{21}E_1^2F_2A_{f_1} + (E_2^2 + E_1^2)(2(\alpha_2 - P_2P_3)C_{21}F_1^2 - P_2P_3(F_2^2\omega_1^2 "
        r"- 2C_{21}F_1F_2) + \frac{K_{pn}\alpha_2}{2}(2F_2^2 + 4C_{21}F_1F_2))",
        {
            "as printed": -2 * a2 * c21 * E1**2 * F2 * Af1
            + EE
            * (
                2 * (a2 - P23) * c21 * F1**2
                - P23 * (F2**2 * w1**2 - 2 * c21 * F1 * F2)
                + Kpn * a2 / 2 * (2 * F2**2 + 4 * c21 * F1 * F2)
            )
        },
    ),
    Printed(
        "R222",
        A28,
        r"R_{222} = -2\alpha_2C_{22}E_1^2F_2A_{f_1} + (E_2^2 + E_1^2) \left(\frac{K_{pn} \alpha_2}{2} (2F_2^2 + 4C_{22} "
        r"F_1 F_2) - P_2 P_3 (F_2^2 \omega_2^2 - 2C_{22} F_1 F_2) + 2(\alpha_2 - P_2 P_3) C_{22} F_1^2 \right)",
        {
            "as printed": -2 * a2 * c22 * E1**2 * F2 * Af1
            + EE
            * (
                Kpn * a2 / 2 * (2 * F2**2 + 4 * c22 * F1 * F2)
                - P23 * (F2**2 * w2**2 - 2 * c22 * F1 * F2)
                + 2 * (a2 - P23) * c22 * F1**2
            )
        },
    ),
    Printed(
        "Q123",
        A28,
        r"Q_{123} = (P_2P_3 - \alpha_2)C_{21}^2\omega_1^2(2 + C_{21}) + P_2P_3 \left(\frac{-3C_{21}^2\omega_1^2(2 + "
        r"C_{21})}{2} \right) + K_{pn}\alpha_2 \left(\frac{3C_{21}^2(2 + C_{21})}{2} \right)",
        {
            "as printed": (P23 - a2) * c21**2 * w1**2 * (2 + c21)
            + P23 * (-3 * c21**2 * w1**2 * (2 + c21) / 2)
            + Kpn * a2 * (3 * c21**2 * (2 + c21) / 2)
        },
    ),
    Printed(
        "Q223",
        A28,
        r"Q_{223} = (\alpha_2 - P_2P_3)C_{21}\omega_1^2 - 3P_2P_3C_{21}^2 \frac{\omega_1^2}{2} + 3K_{pn}\alpha_2 \frac{C_{21}^2}{2}",
        {"as printed": (a2 - P23) * c21 * w1**2 - 3 * P23 * c21**2 * w1**2 / 2 + 3 * Kpn * a2 * c21**2 / 2},
    ),
    Printed(
        "R124",
        A28,
        r"R_{124} = P_2P_3 \left(\frac{-3C_{22}^2\omega_2^2(2 + C_{22})}{2} \right) + (P_2P_3 - \alpha_2)(C_{22}^2\omega_2^2"
        r"(2 + C_{22})) + K_{pn}\alpha_2 \left(\frac{3C_{22}^2(2 + C_{22})}{2} \right)",
        {
            "as printed": P23 * (-3 * c22**2 * w2**2 * (2 + c22) / 2)
            + (P23 - a2) * (c22**2 * w2**2 * (2 + c22))
            + Kpn * a2 * (3 * c22**2 * (2 + c22) / 2)
        },
    ),
    Printed(
        "R224",
        A28,
        r"R_{224} = (\alpha_2 - P_2 P_3) C_{22} \omega_2^2 - 3P_2 P_3 C_{22}^2 \frac{\omega_2^2}{2} + 3K_{pn} \alpha_2 \frac{C_{22}^2}{2}",
        {"as printed": (a2 - P23) * c22 * w2**2 - 3 * P23 * c22**2 * w2**2 / 2 + 3 * Kpn * a2 * c22**2 / 2},
    ),
    Printed(
        "Q124",
        A28,
        r"Q_{124} = -P_2P_3C_{22}^2\omega_1^2(2 + C_{21}) - 2\alpha_2C_{21}C_{22}\omega_2^2(2 + C_{22}) + K_{pn}\alpha_2 "
        r"\left(\frac{2C_{22}^2(2 + C_{21}) + 4C_{21}C_{22}(2 + C_{22})}{2} \right)",
        {
            "as printed": -P23 * c22**2 * w1**2 * (2 + c21)
            - 2 * a2 * c21 * c22 * w2**2 * (2 + c22)
            + Kpn * a2 * ((2 * c22**2 * (2 + c21) + 4 * c21 * c22 * (2 + c22)) / 2)
        },
    ),
    Printed(
        "Q224",
        A28,
        r"Q_{224} = K_{pn} \alpha_2 C_{22} (C_{22} + 2C_{21}) - P_2 P_3 (C_{22}^2 \omega_1^2 + 2C_{21} C_{22} \omega_2^2) "
        r"- 2(\alpha_2 - P_2 P_3) C_{21} \omega_2^2",
        {
            "as printed": Kpn * a2 * c22 * (c22 + 2 * c21)
            - P23 * (c22**2 * w1**2 + 2 * c21 * c22 * w2**2)
            - 2 * (a2 - P23) * c21 * w2**2
        },
        edits={
            "the sign of the last term: + 2(alpha2 - P2P3) C21 omega2^2": Kpn * a2 * c22 * (c22 + 2 * c21)
            - P23 * (c22**2 * w1**2 + 2 * c21 * c22 * w2**2)
            + 2 * (a2 - P23) * c21 * w2**2
        },
    ),
    Printed(
        "R123",
        A28,
        r"R_{123} = -P_2P_3C_{21}^2\omega_2^2(2 + C_{22}) - 2\alpha_2C_{21}C_{22}\omega_1^2(2 + C_{21}) + K_{pn}\alpha_2"
        r"\left(\frac{2C_{21}^2(2 + C_{22}) + 4C_{21}C_{22}(2 + C_{21})}{2} \right)",
        {
            "as printed": -P23 * c21**2 * w2**2 * (2 + c22)
            - 2 * a2 * c21 * c22 * w1**2 * (2 + c21)
            + Kpn * a2 * ((2 * c21**2 * (2 + c22) + 4 * c21 * c22 * (2 + c21)) / 2)
        },
    ),
    Printed(
        "R223",
        A28,
        r"R_{223} = K_{pn} \alpha_2 C_{21} (C_{21} + 2C_{22}) - P_2 P_3 (C_{21}^2 \omega_2^2 + 2C_{21} C_{22} \omega_1^2) "
        r"- 2(\alpha_2 - P_2 P_3) C_{22} \omega_1^2",
        {
            "as printed": Kpn * a2 * c21 * (c21 + 2 * c22)
            - P23 * (c21**2 * w2**2 + 2 * c21 * c22 * w1**2)
            - 2 * (a2 - P23) * c22 * w1**2
        },
        edits={
            "the sign of the last term: + 2(alpha2 - P2P3) C22 omega1^2": Kpn * a2 * c21 * (c21 + 2 * c22)
            - P23 * (c21**2 * w2**2 + 2 * c21 * c22 * w1**2)
            + 2 * (a2 - P23) * c22 * w1**2
        },
    ),
    Printed(
        "Q13",
        A28,
        r"Q_{13} = -P_2P_3(\frac{F_2^2\omega_2^2(2 + C_{22})}{2} + C_{22}F_2(2F_1 + F_2)) + K_{pn}\alpha_2F_2(\ldots) "
        r"- (P_2P_3 - \alpha_2)(F_2^2\omega_2(2 + C_{22}) + (\omega_2 + 1)C_{22}F_2(2F_1 + F_2))",
        {
            "as printed": -P23 * (F2**2 * w2**2 * (2 + c22) / 2 + c22 * F2 * (2 * F1 + F2))
            + Kpn * a2 * F2 * ((F2 * (2 + c22) + 2 * c22 * (2 * F1 + F2)) / 2)
            - (P23 - a2) * (F2**2 * w2 * (2 + c22) + (w2 + 1) * c22 * F2 * (2 * F1 + F2))
        },
    ),
    Printed(
        "R13",
        A28,
        r"R_{13} = -P_2P_3(\frac{F_2^2\omega_1^2(2 + C_{21})}{2} + C_{21}F_2(2F_1 + F_2)) + K_{pn}\alpha_2F_2(\ldots) "
        r"+ (P_2P_3 - \alpha_2)(F_2^2\omega_1(2 + C_{21}) + (\omega_1 - 1)C_{21}F_2(2F_1 + F_2))",
        {
            "as printed": -P23 * (F2**2 * w1**2 * (2 + c21) / 2 + c21 * F2 * (2 * F1 + F2))
            + Kpn * a2 * F2 * ((F2 * (2 + c21) + 2 * c21 * (2 * F1 + F2)) / 2)
            + (P23 - a2) * (F2**2 * w1 * (2 + c21) + (w1 - 1) * c21 * F2 * (2 * F1 + F2))
        },
    ),
    Printed(
        "Q14",
        A28,
        r"Q_{14} = F_2^2(2F_1 + F_2) \left(\frac{\alpha_2(2 + K_{pn}) - 3P_2P_3}{2} \right)",
        {"as printed": F2**2 * (2 * F1 + F2) * ((a2 * (2 + Kpn) - 3 * P23) / 2)},
    ),
    Printed(
        "Q24",
        A28,
        r"Q_{24} = \frac{F_1 F_2}{2} (F_1 (P_2 P_3 - 2\alpha_2) + F_2 K_{pn} \alpha_2)",
        {"as printed": F1 * F2 / 2 * (F1 * (P23 - 2 * a2) + F2 * Kpn * a2)},
        edits={
            "the P2P3 terms: (F1 F2/2)(2 F1 (P2P3 - alpha2) + F2 (Kpn alpha2 - P2P3))": F1
            * F2
            / 2
            * (2 * F1 * (P23 - a2) + F2 * (Kpn * a2 - P23))
        },
    ),
    Printed(
        "Q15",
        A28,
        r"Q_{15} = \alpha_2(2A_{f_1} + A_{f_2})E_1C_{22}F_2",
        {"as printed": a2 * (2 * Af1 + Af2) * E1 * c22 * F2},
        note="printed twice, the same both times",
    ),
    Printed("Q25", A28, r"Q_{25} = \alpha_2A_{f_1}E_1C_{22}F_2", {"as printed": a2 * Af1 * E1 * c22 * F2}),
    Printed(
        "Q16",
        A28,
        r"Q_{16} = \alpha_2(2A_{f_1} + A_{f_2})E_1 \frac{F_2^2}{2}",
        {"as printed": a2 * (2 * Af1 + Af2) * E1 * F2**2 / 2},
    ),
    Printed("Q26", A28, r"Q_{26} = \alpha_2A_{f_1}E_1 \frac{F_2^2}{2}", {"as printed": a2 * Af1 * E1 * F2**2 / 2}),
    Printed(
        "R15",
        A28,
        r"R_{15} = \alpha_2(2A_{f_1} + A_{f_2})E_1C_{21}F_2",
        {"as printed": a2 * (2 * Af1 + Af2) * E1 * c21 * F2},
    ),
    Printed("R25", A28, r"R_{25} = \alpha_2A_{f_1}E_1C_{21}F_2", {"as printed": a2 * Af1 * E1 * c21 * F2}),
]


def _L(k, idx, rows):
    """L_{k idx} of the appendix: mode 1 projects Q on (D11, D12), mode 2 R on (D21, D22)."""
    letter, d1, d2 = ("Q", D11, D12) if k == 1 else ("R", D21, D22)
    return sym(f"{letter}1{idx}") * d1 + sym(f"{letter}2{idx}") * d2


_L_TEXT = {
    1: r"L_{1k} = Q_{1k}D_{11} + Q_{2k}D_{12}, L_{12k} = Q_{12k}D_{11} + Q_{22k}D_{12}",
    2: r"L_{2k} = R_{1k}D_{21} + R_{2k}D_{22}, L_{22k} = R_{12k}D_{21} + R_{22k}D_{22}",
}
PROJECTIONS = [
    Printed(f"L{k}{idx}", A28, _L_TEXT[k], {"as printed": _L(k, idx, None)})
    for k, idxs in (
        (1, ("1", "21", "22", "23", "24", "3", "4", "5", "6")),
        (2, ("1", "21", "22", "23", "24", "3", "5")),
    )
    for idx in idxs
]
L11, L21 = sym("L11 L21")
_J_TEXT = {
    1: r"J_{12k} = \frac{L_{12k}}{\omega_1 L_{11}}, J_{1k} = \frac{L_{1k}}{\omega_1 L_{11}}",
    2: r"J_{22k} = \frac{L_{22k}}{\omega_2 L_{21}}, J_{2k} = \frac{L_{2k}}{\omega_2 L_{21}}",
}
COEFFICIENTS = [
    Printed(
        f"J{k}{idx}",
        A28,
        _J_TEXT[k],
        {"as printed": sym(f"L{k}{idx}") / ((w1 if k == 1 else w2) * (L11 if k == 1 else L21))},
        compare=f"J{k}{idx}s" if len(idx) == 1 else "",
    )
    for k, idxs in ((1, ("21", "22", "23", "24", "3", "4", "5", "6")), (2, ("21", "22", "23", "24", "3", "5")))
    for idx in idxs
]
J13, J14, J15, J16, J23, J25 = sym("J13 J14 J15 J16 J23 J25")
# eq. 28 in the engine's frame (the conjugate of the paper's x + i y, as for eq. 27): x' has -Ja1 z + Ja2 w,
# so the A2 coefficient is -Ja1 + i Ja2 = -J131 + i J132; the forcing -Ja3 + i Ja4 = -J14r + i J14; z' has
# -Ja5 x + Ja6 y: the A1 coefficient of A2' is -Ja5 + i Ja6 = -J231 + i J232.
JA = [
    Printed(
        "Ja1",
        "eq. 28",
        r"J_{a1} = 2J_{13}E_1E_2 - J_{15}E_2",
        {"as printed": 2 * J13 * E1 * E2 - J15 * E2},
        compare="J131",
    ),
    Printed(
        "Ja2",
        "eq. 28",
        r"J_{a2} = J_{13}(E_2^2 - E_1^2) + J_{15}E_1",
        {"as printed": J13 * (E2**2 - E1**2) + J15 * E1},
        compare="J132",
    ),
    Printed(
        "Ja3",
        "eq. 28",
        r"J_{a3} = J_{14}E_1(3E_2^2 - E_1^2) - J_{16}(E_2^2 - E_1^2)",
        {"as printed": J14 * E1 * (3 * E2**2 - E1**2) - J16 * (E2**2 - E1**2)},
        compare="J14r",
    ),
    Printed(
        "Ja4",
        "eq. 28",
        r"J_{a4} = J_{14}E_2(E_2^2 - 3E_1^2) + 2J_{16}E_1E_2",
        {"as printed": J14 * E2 * (E2**2 - 3 * E1**2) + 2 * J16 * E1 * E2},
        compare="J14",
    ),
    Printed(
        "Ja5",
        "eq. 28",
        r"J_{a5} = 2J_{23}E_1E_2 - J_{25}E_2",
        {"as printed": 2 * J23 * E1 * E2 - J25 * E2},
        compare="J231",
        edits={
            "the sign of the E1 term (mode 2's A1 term carries conj(i E1 + E2)): -2 J23 E1 E2 - J25 E2": -2
            * J23
            * E1
            * E2
            - J25 * E2
        },
    ),
    Printed(
        "Ja6",
        "eq. 28",
        r"J_{a6} = J_{23}(E_2^2 - E_1^2) + J_{25}E_1",
        {"as printed": J23 * (E2**2 - E1**2) + J25 * E1},
        compare="J232",
        edits={
            "the sign of the E1 term (mode 2's A1 term carries conj(i E1 + E2)): J23 (E2^2 - E1^2) - J25 E1": J23
            * (E2**2 - E1**2)
            - J25 * E1
        },
    ),
]

FORMULAS = FIRST_ORDER + ROWS + PROJECTIONS + COEFFICIENTS + JA

# Names the recipe uses that the appendix never defines (eq. 28's terms need them).
UNDEFINED = {"Q23": "L13 = Q13 D11 + Q23 D12", "R23": "L23 = R13 D21 + R23 D22"}
