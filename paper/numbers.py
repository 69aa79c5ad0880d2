"""Numbers quoted in the paper's text, gathered from results/ into one JSON file."""

import json
from pathlib import Path

import numpy as np

from swimgeom.derivation.parameters import canonical
from swimgeom.files.write import write_json

inp = snakemake.input
out = {"cases": {}}
for path, coords in zip(inp.summaries, inp.coordinates, strict=True):
    summary = json.loads(Path(path).read_text())
    case = Path(path).parent.name
    # every parameter of the swimmer, defaults filled in: the text quotes them too
    summary["parameters"] = canonical(summary["regime"], **summary["parameters"])
    with np.load(coords) as f:
        summary["coordinates_check"] = json.loads(str(f["check"]))
        summary["grid_points"] = len(f["alpha"])
        summary["grid_half_width"] = float(f["alpha"][-1])
    out["cases"][case] = summary
with np.load(inp.fields_paper) as a, np.load(inp.fields_potential_flow) as b:
    ca, cb = a["curl_original"][..., 2], b["curl_original"][..., 2]
    out["added_mass"] = {
        "max_abs_theta_height_paper": float(np.max(np.abs(ca))),
        "max_abs_theta_height_potential_flow": float(np.max(np.abs(cb))),
        "max_abs_difference": float(np.max(np.abs(cb - ca))),
    }
out["strokes"] = {}
for path in inp.strokes:
    data = json.loads(Path(path).read_text())
    out["strokes"][Path(path).parent.name] = {
        "parameters": data["parameters"],
        "c_tow": data["c_tow"],
        "order": data["order"],
        "joint_limit": data["joint_limit"],
        **{
            # wall_time is left out: numbers.json (and the paper) must be reproducible bytes
            name: {k: v for k, v in o.items() if k not in ("samples", "coefficients", "wall_time")}
            for name, o in data["objectives"].items()
        },
        **data["comparison"],
    }
# the coupled solver's accuracy as measured when each table was made
out["tables"] = {}
for path in inp.tables:
    with np.load(path) as f:
        report = json.loads(str(f["report"]))
    out["tables"][Path(path).parent.name] = report
# the slenderness study: per aspect ratio, one isolated link and the decoupled and coupled
# Purcell peaks (None where the sampled amplitudes do not bracket a peak)
out["slenderness"] = []
study = snakemake.params.slenderness
for decoupled, coupled in zip(study["decoupled"], study["coupled"], strict=True):
    dec, cou = out["cases"][decoupled], out["cases"][coupled]
    out["slenderness"].append(
        {
            "aspect_ratio": dec["parameters"]["aspect_ratio"],
            **out["tables"][decoupled]["isolated_link"],
            "decoupled_peak_dx": dec["peak_dx"] if dec["peak_amplitude"] is not None else None,
            "coupled_peak_dx": cou["peak_dx"] if cou["peak_amplitude"] is not None else None,
        }
    )
# the stroke-shape study: how much of its convex hull each optimum leaves uncovered
SHAPE_KEYS = ("hull_deficit", "pinched", "crossed", "distance")
out["stroke_shapes"] = [
    {
        "case": case,
        "parameters": canonical("low_re", **out["strokes"][case]["parameters"]),
        **{
            name: {k: out["strokes"][case][name][k] for k in SHAPE_KEYS}
            for name in ("efficiency", "max_displacement")
        },
    }
    for case in snakemake.params.stroke_study
]
# the design study the paper reports: its settings, grid and the optimum of each quantity
study = json.loads(Path(inp.study_meta).read_text())
with Path(inp.study_table).open() as f:
    header = f.readline().strip().split(",")
    points = sum(1 for _ in f)
out["study"] = {
    "name": Path(inp.study_meta).parent.name,
    "regime": study["regime"],
    "settings": study["settings"],
    "parameters": [k for k, c in study["columns"].items() if c["description"] == "parameter"],
    "points": points,
    "optimum_along": study["optimum_along"],
    "optima": study["optima"],
}
write_json(Path(snakemake.output[0]), out)
