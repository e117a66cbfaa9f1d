"""The paper's hand-set FIS tree (§2.6), as code: ``configs/fis/manual.yaml`` is
``dump_model(manual_model())``. The wiring (the paper's Figure 3 is missing,
SPEC §6 erratum 7) is drawn in docs/fis-tree.md.

Every variable has three terms, trapezoid shoulders and a triangle in the
middle, symmetric about the universe's centre. Every rule base except A2
(the paper's Table 1) is antisymmetric under a left/right (or up/down)
mirror, so mirrored geometry gives mirrored commands.
"""

from __future__ import annotations

from fisra_companion.fis.model import FisModel, Rule, System, Term, TreeInput, Variable

RESOLUTION = 101

TREE_INPUTS = (
    (
        "bearing_deg",
        "deg",
        "psi_oi: bearing of the intruder from the ownship nose, (-180, 180], right positive",
    ),
    ("rel_heading_deg", "deg", "psi_i/o = psi_i - psi_o, wrapped to (-180, 180]"),
    ("desired_turn_deg", "deg", "psi^d - psi: the turn the target follower wants, (-180, 180]"),
    ("d_h_m", "m", "d_h: horizontal distance to the intruder (eq. 24)"),
    ("v_x_mps", "m/s", "V_x: horizontal closure rate, positive closing (eq. 27)"),
    ("dh_target_m", "m", "Delta h_T: target height above the ownship (eq. 17)"),
    ("d_v_m", "m", "d_v = p_di - p_do: intruder below positive (eq. 25)"),
    ("abs_d_v_m", "m", "|d_v|: vertical separation"),
    ("v_z_mps", "m/s", "V_z: vertical closure rate, positive closing"),
)
TREE_OUTPUTS = ("dpsi_ca_deg", "dvx_ca_mps", "dh_ca_m", "dvz_ca_mps", "w_h")


def _signed(
    name: str,
    half: float,
    knee: float,
    unit: str,
    labels=("Negative", "Zero", "Positive"),
    default=None,
):
    lo, mid, hi = labels
    return Variable(
        name,
        (-half, half),
        (
            Term(lo, "trapezoid", (-half, -half, -knee, 0.0)),
            Term(mid, "triangle", (-knee, 0.0, knee)),
            Term(hi, "trapezoid", (0.0, knee, half, half)),
        ),
        unit,
        default,
    )


def _positive(name: str, top: float, unit: str, labels=("Low", "Medium", "High"), default=None):
    q = top / 4
    lo, mid, hi = labels
    return Variable(
        name,
        (0.0, top),
        (
            Term(lo, "trapezoid", (0.0, 0.0, q, 2 * q)),
            Term(mid, "triangle", (q, 2 * q, 3 * q)),
            Term(hi, "trapezoid", (2 * q, 3 * q, top, top)),
        ),
        unit,
        default,
    )


def _table(a: Variable, b: Variable, out: Variable, rows: list[list[str]]) -> tuple[Rule, ...]:
    """Rules from a 3x3 table: rows are ``a``'s terms, columns ``b``'s."""
    return tuple(
        Rule(((a.name, ta.name), (b.name, tb.name)), ((out.name, rows[i][j]),))
        for i, ta in enumerate(a.terms)
        for j, tb in enumerate(b.terms)
    )


def _system(name: str, a: Variable, b: Variable, out: Variable, rows, description: str) -> System:
    return System(
        name,
        (a, b),
        (out,),
        _table(a, b, out, rows),
        resolution=RESOLUTION,
        description=description,
    )


SENSE = ("Left", "Zero", "Right")
VSENSE = ("Descend", "Zero", "Climb")


def manual_model() -> FisModel:
    bearing = _signed("bearing_deg", 180, 60, "deg", ("Left", "Ahead", "Right"))
    rel_hdg = _signed("rel_heading_deg", 180, 90, "deg")
    turn = _signed("desired_turn_deg", 180, 90, "deg")
    d_h = _positive("d_h_m", 1200, "m")
    v_x = _signed("v_x_mps", 60, 20, "m/s")
    dh_t = _signed("dh_target_m", 200, 50, "m")
    d_v = _signed("d_v_m", 300, 60, "m", ("Above", "Level", "Below"))
    abs_dv = _positive("abs_d_v_m", 300, "m")
    v_z = _signed("v_z_mps", 10, 3, "m/s")

    geom = _signed("a_geom_sense", 1, 0.5, "", SENSE, 0.0)
    sense = _signed("a_sense", 1, 0.5, "", SENSE, 0.0)
    a_threat = _positive("a_threat", 1, "", default=0.0)
    dpsi = _signed("dpsi_ca_deg", 90, 45, "deg", SENSE, 0.0)
    dvx = _signed("dvx_ca_mps", 10, 5, "m/s", ("Decrease", "Zero", "Increase"), 0.0)
    b_sense = _signed("b_sense", 1, 0.5, "", VSENSE, 0.0)
    b_threat = _positive("b_threat", 1, "", default=0.0)
    dh = _signed("dh_ca_m", 150, 75, "m", ("Down", "Zero", "Up"), 0.0)
    dvz = _signed("dvz_ca_mps", 5, 2.5, "m/s", ("Decrease", "Zero", "Increase"), 0.0)
    h_urg = _positive("c_h_urgency", 1, "", default=0.0)
    v_dom = _positive("c_v_dominance", 1, "", default=0.0)
    w_h = _positive("w_h", 1, "", default=0.5)

    def sense_of(v: Variable) -> Variable:  # an input copy of an intermediate output
        return Variable(v.name, v.universe, v.terms, v.unit)

    systems = (
        _system("A1", bearing, rel_hdg, geom,
                [["Right", "Right", "Right"], ["Right", "Zero", "Left"], ["Left", "Left", "Left"]],
                "turn away from the intruder's side; head-on (rel. heading 180) breaks left"),
        _system("A2", rel_hdg, d_h, a_threat,
                [["High", "Medium", "Medium"], ["Medium", "Low", "Low"], ["Medium", "Low", "Low"]],
                "the paper's Table 1: horizontal threat from relative heading and distance"),
        _system("A5", sense_of(geom), turn, sense,
                [["Left", "Left", "Left"], ["Left", "Zero", "Right"], ["Right", "Right", "Right"]],
                "geometry decides the sense; with none, turn the way the target lies"),
        _system("A3", sense_of(sense), d_h, dpsi,
                [["Left", "Left", "Zero"], ["Zero", "Zero", "Zero"], ["Right", "Right", "Zero"]],
                "heading change: the sense, larger when close"),
        _system("A4", sense_of(a_threat), v_x, dvx,
                [["Zero", "Zero", "Zero"], ["Zero", "Zero", "Decrease"], ["Zero", "Decrease", "Decrease"]],
                "slow the closure when the threat is high and closing"),
        _system("B1", d_v, dh_t, b_sense,
                [["Descend", "Descend", "Descend"], ["Descend", "Zero", "Climb"], ["Climb", "Climb", "Climb"]],
                "move away vertically; co-altitude follows the target's side"),
        _system("B2", abs_dv, v_z, b_threat,
                [["Medium", "High", "High"], ["Low", "Medium", "High"], ["Low", "Low", "Medium"]],
                "vertical threat from separation and vertical closure"),
        _system("B3", sense_of(b_sense), sense_of(b_threat), dh,
                [["Zero", "Down", "Down"], ["Zero", "Zero", "Zero"], ["Zero", "Up", "Up"]],
                "altitude change: the sense, scaled by the threat"),
        _system("B4", sense_of(b_threat), v_z, dvz,
                [["Zero", "Zero", "Zero"], ["Zero", "Zero", "Decrease"], ["Zero", "Decrease", "Decrease"]],
                "slow the vertical closure when threatening"),
        _system("C1", d_h, v_x, h_urg,
                [["Medium", "High", "High"], ["Low", "Medium", "High"], ["Low", "Low", "Medium"]],
                "horizontal urgency: close and closing"),
        _system("C2", abs_dv, v_z, v_dom,
                [["Low", "Low", "Low"], ["Medium", "Medium", "Low"], ["High", "High", "Medium"]],
                "vertical dominance: already apart vertically and not closing"),
        _system("C3", sense_of(h_urg), sense_of(v_dom), w_h,
                [["Medium", "Low", "Low"], ["High", "Medium", "Low"], ["High", "High", "Medium"]],
                "W_h, the horizontal weight; W_v = 1 - W_h"),
    )  # fmt: skip
    return FisModel(
        name="paper-manual",
        inputs=tuple(TreeInput(n, u, d) for n, u, d in TREE_INPUTS),
        outputs=TREE_OUTPUTS,
        systems=systems,
        provenance={"kind": "manual", "source": "fisra_companion.fis.paper.manual_model"},
        description="The paper's hand-set 3D FIS-RA tree (§2.6): FIS-A horizontal, FIS-B vertical, FIS-C weights.",
    )
