import glob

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


# Python sources of each stage: inputs of the rules that run them, so a code change reruns
# exactly what it affects (shell rules calling the `swimgeom` CLI are otherwise blind to it).
SOURCES = {
    stage: sorted(glob.glob(f"{stage}/*.py"))
    for stage in ("derivation", "model", "figures", "fmu")
}
