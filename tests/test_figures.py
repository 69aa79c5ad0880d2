"""Figure helpers: titles come from the parameters a results file records, not from defaults."""

import json

from swimgeom.figures.common import regime_title


def test_regime_title_reads_the_recorded_parameters():
    assert regime_title({"regime": "low_re", "parameters": {}}) == "low Re (RFT, r = 2)"
    npz_like = {"regime": "low_re", "parameters": json.dumps({"drag_ratio": "3"})}
    assert regime_title(npz_like) == "low Re (RFT, r = 3)"
    high = {"regime": "high_re", "parameters": {"aspect_ratio": 8, "added_mass": "potential_flow"}}
    assert regime_title(high) == "high Re (ideal fluid, a/b = 8, potential-flow M_θ)"
