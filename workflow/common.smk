import glob

from swimgeom.workflow.config import ConfigError
from swimgeom.workflow.sources import closure
from swimgeom.workflow.studies import load as load_study

# Cases the model stage runs: the two regimes of the paper, plus the potential-flow variant of
# the high-Re added mass for the comparison figure. Each case is (regime, parameters).
CASES = {
    "low_re": ("low_re", config["regimes"]["low_re"]),
    "high_re": ("high_re", config["regimes"]["high_re"]),
    "high_re_potential_flow": (
        "high_re",
        {**config["regimes"]["high_re"], "added_mass": "potential_flow"},
    ),
}
# the coupled swimmers and their decoupled twins of the same geometry: connections from the
# solvers, tabulated (results/<case>/connection_table.npz). High Re: three ellipses in 2D
# potential flow (the high_re length, aspect ratio, density); low Re: three prolate spheroids
# in 3D Stokes flow (the low_re length), and the slenderness study's other aspect ratios.
COUPLED = {}
COUPLED_POINTS = {}
_gap = config["coupled"]["joint_gap"]
_ideal = {k: v for k, v in config["regimes"]["high_re"].items() if k != "added_mass"}
_stokes_aspect = config["coupled"]["low_re_aspect_ratio"]
for _model in ("coupled", "decoupled"):
    COUPLED[f"high_re_{_model}"] = (
        "high_re",
        {**_ideal, "hydrodynamics": _model, "joint_gap": _gap},
    )
    for _aspect in dict.fromkeys([_stokes_aspect, *config["coupled"]["slenderness"]]):
        _name = f"low_re_{_model}" + (
            "" if _aspect == _stokes_aspect else f"_ar{_aspect:g}"
        )
        COUPLED[_name] = (
            "low_re",
            {
                "length": config["regimes"]["low_re"]["length"],
                "hydrodynamics": _model,
                "joint_gap": _gap,
                "aspect_ratio": _aspect,
            },
        )
        if _aspect != _stokes_aspect:
            COUPLED_POINTS[_name] = config["coupled"]["slenderness_table_points"]
CASES.update(COUPLED)
# the stroke-shape study (low Re): the paper's RFT model at other drag ratios
DRAG_RATIO_CASES = {
    f"low_re_r{r:g}": ("low_re", {**config["regimes"]["low_re"], "drag_ratio": r})
    for r in config["strokes"]["drag_ratios"]
}
CASES.update(DRAG_RATIO_CASES)
# the cases each regime's coupling comparison puts side by side (figures, the paper)
HIGH_RE_CASES = [
    "high_re",
    "high_re_potential_flow",
    "high_re_decoupled",
    "high_re_coupled",
]
LOW_RE_CASES = ["low_re", "low_re_decoupled", "low_re_coupled"]
# the models whose low-Re optimal strokes the stroke-shape study compares
STROKE_STUDY = ["low_re", *DRAG_RATIO_CASES, *LOW_RE_CASES[1:]]
# the slenderness study (low Re): each aspect ratio's decoupled and coupled case
SLENDERNESS = {
    model: [
        f"low_re_{model}" + ("" if a == _stokes_aspect else f"_ar{a:g}")
        for a in sorted(config["coupled"]["slenderness"])
    ]
    for model in ("decoupled", "coupled")
}
REGIMES = ["low_re", "high_re"]
# the cases the explorer offers: the closed forms (their optimized coordinates and optimal
# strokes tabulated) and the coupled comparison's tabulated connections
EXPLORER_CASES = [
    c for c in CASES if c not in COUPLED or c in HIGH_RE_CASES + LOW_RE_CASES
]
# design studies: every config/studies/<name>.yaml (checked here, before any job; target rule
# study_<name>); the paper reports config["studies"]["paper"]
STUDIES = {}
for _path in sorted(Path("config/studies").glob("*.yaml")):
    if _path.stem != "schema":
        try:
            STUDIES[_path.stem] = load_study(_path)
        except ConfigError as exc:
            raise WorkflowError(str(exc)) from None
PAPER_STUDY = config["studies"]["paper"]
if PAPER_STUDY not in STUDIES:
    raise WorkflowError(
        f"config studies.paper = {PAPER_STUDY!r}: no config/studies/{PAPER_STUDY}.yaml "
        f"(studies: {', '.join(STUDIES)})"
    )


wildcard_constraints:
    case="|".join(CASES),
    regime="|".join(REGIMES),
    study="|".join(STUDIES),
    point="[^/]+",


def case_regime(wildcards):
    return CASES[wildcards.case][0]


def case_params(wildcards):
    """--param NAME=VALUE for every configured parameter of a case."""
    params = CASES[wildcards.case][1]
    return " ".join(f"--param {k}={v}" for k, v in sorted(params.items()))


def table_points(wildcards):
    return COUPLED_POINTS.get(wildcards.case, config["coupled"]["table_points"])


def case_table(wildcards):
    """The connection table a coupled case's steps read (none for closed forms)."""
    if wildcards.case in COUPLED:
        return [f"results/{wildcards.case}/connection_table.npz"]
    return []


def case_flags(wildcards):
    """The model steps' flags: the case's parameters, and --table for the coupled cases."""
    return " ".join(
        [case_params(wildcards), *(f"--table {t}" for t in case_table(wildcards))]
    )


# The Python files each step's code imports: inputs of the rules that run them, so a code
# change reruns exactly what it affects (rules calling the `swimgeom` CLI are otherwise blind
# to it; script rules see only their own script).
SOURCES = {
    "derivation": closure("swimgeom.derivation.export"),
    "model": closure("swimgeom.model.cli", "swimgeom.hydrodynamics.table"),
    "hydrodynamics": closure("swimgeom.hydrodynamics.cli"),
    "fmu_build": closure("swimgeom.fmu.build"),
    "fmu_check": closure("swimgeom.fmu.checks"),
    "figures": closure("swimgeom.figures.common"),
    "paper": closure("swimgeom.files.provenance", "swimgeom.derivation.parameters"),
    "explorer": closure("swimgeom.explorer.cli", "swimgeom.explorer.build"),
}


def study_point_flags(wildcards):
    """The point's parameters, the study's varied names and its settings as CLI flags."""
    study = STUDIES[wildcards.study]
    params = study.points[wildcards.point]
    s = study.settings
    return " ".join(
        [
            study.regime,
            *(f"--param {k}={v}" for k, v in params.items()),
            *(f"--varied {k}" for k in study.varied if k in params),
            f"--quantities {','.join(study.quantities)}",
            f"--points {s['optimization_points']} --half-width {s['half_width']!r}",
            f"--amplitudes {s['amplitudes']} --tolerance {s['tolerance']!r}",
            f"--order {s['stroke_order']} --joint-limit {s['joint_limit']!r}",
            f"--height-points {s['height_points']} --table-points {s['table_points']}",
        ]
    )


def study_point_runtime(wildcards):
    """Minutes a point may take on a cluster: a closed-form point 3.5 s, a coupled or
    decoupled one up to two minutes (it builds its connection table first)."""
    params = STUDIES[wildcards.study].points[wildcards.point]
    return 5 if params.get("hydrodynamics", "paper") == "paper" else 30
