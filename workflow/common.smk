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
REGIMES = ["low_re", "high_re"]


wildcard_constraints:
    case="|".join(CASES),
    regime="|".join(REGIMES),


def case_regime(wildcards):
    return CASES[wildcards.case][0]


def case_flags(wildcards):
    """--param NAME=VALUE for every configured parameter of a case."""
    params = CASES[wildcards.case][1]
    return " ".join(f"--param {k}={v}" for k, v in sorted(params.items()))


# The Python files each step's code imports: inputs of the rules that run them, so a code
# change reruns exactly what it affects (rules calling the `swimgeom` CLI are otherwise blind
# to it; script rules see only their own script).
SOURCES = {
    "derivation": closure("swimgeom.derivation.cli"),
    "model": closure("swimgeom.model.cli"),
    "fmu_build": closure("swimgeom.fmu.build"),
    "fmu_check": closure("swimgeom.fmu.checks"),
    "figures": closure("swimgeom.figures.common"),
    "paper": closure("swimgeom.files.provenance", "swimgeom.derivation.parameters"),
}
