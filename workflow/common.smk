import glob

from swimgeom.workflow.sources import closure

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
# the coupled high-Re swimmer and its decoupled twin of the same geometry: connections from
# the boundary-integral solver, tabulated (results/<case>/connection_table.npz)
COUPLED = {}
for _model in ("coupled", "decoupled"):
    _params = {
        k: v for k, v in config["regimes"]["high_re"].items() if k != "added_mass"
    }
    _params.update(hydrodynamics=_model, joint_gap=config["coupled"]["joint_gap"])
    COUPLED[f"high_re_{_model}"] = ("high_re", _params)
CASES.update(COUPLED)
# the high-Re cases the coupling comparison puts side by side (figure 11, the paper)
HIGH_RE_CASES = ["high_re", "high_re_potential_flow", *COUPLED]
REGIMES = ["low_re", "high_re"]


wildcard_constraints:
    case="|".join(CASES),
    regime="|".join(REGIMES),


def case_regime(wildcards):
    return CASES[wildcards.case][0]


def case_params(wildcards):
    """--param NAME=VALUE for every configured parameter of a case."""
    params = CASES[wildcards.case][1]
    return " ".join(f"--param {k}={v}" for k, v in sorted(params.items()))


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
    "derivation": closure("swimgeom.derivation.cli"),
    "model": closure("swimgeom.model.cli", "swimgeom.hydrodynamics.table"),
    "hydrodynamics": closure("swimgeom.hydrodynamics.cli"),
    "fmu_build": closure("swimgeom.fmu.build"),
    "fmu_check": closure("swimgeom.fmu.checks"),
    "figures": closure("swimgeom.figures.common"),
    "paper": closure("swimgeom.files.provenance", "swimgeom.derivation.parameters"),
}
