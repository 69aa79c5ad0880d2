"""Parsing and checking of the model steps' options: amplitude lists and shapes (radians).

Light on imports (numpy only), so the workflow's pre-flight check can use the very same rules
as the command line before any job runs.
"""

import math

import numpy as np

from swimgeom.derivation.parameters import ParameterError

MAX_AMPLITUDES = 10_000  # a sweep of 10⁴ amplitudes takes about an hour here


def amplitudes(text: str, half_width: float = math.inf) -> np.ndarray:
    """'START:STOP:STEP' (inclusive) or a comma-separated list, in [0, half_width] rad."""
    form = f"amplitudes {text!r} must be START:STOP:STEP (step > 0) or a list a1,a2,…"
    try:
        numbers = [float(v) for v in str(text).split(":" if ":" in str(text) else ",")]
    except ValueError:
        raise ParameterError(form) from None
    if not all(math.isfinite(v) for v in numbers):
        raise ParameterError(f"amplitudes {text!r} must be finite numbers")
    if ":" in str(text):
        if len(numbers) != 3 or not numbers[2] > 0 or numbers[1] < numbers[0]:
            raise ParameterError(form)
        start, stop, step = numbers
        count = (stop - start) / step + 1
        if count > MAX_AMPLITUDES:
            raise ParameterError(
                f"amplitudes {text!r} give {count:.3g} amplitudes, more than {MAX_AMPLITUDES}: "
                "use a larger step"
            )
        values = start + step * np.arange(int(round(count - 1)) + 1)
    else:
        values = np.array(numbers)
    if np.any(values < 0) or np.any(values > half_width):
        raise ParameterError(
            f"amplitudes {text!r} must lie in [0, {half_width:g}] rad"
            + (" (the optimized-coordinate grid)" if math.isfinite(half_width) else "")
        )
    return values


def shape_pair(item: str, half_width: float) -> tuple[float, float]:
    """'ALPHA1,ALPHA2' in radians, inside the optimized-coordinate grid ±half_width."""
    try:
        a1, a2 = (float(v) for v in str(item).split(","))
    except ValueError:
        raise ParameterError(f"shape {item!r} must be ALPHA1,ALPHA2 in radians") from None
    if not (abs(a1) <= half_width and abs(a2) <= half_width):
        raise ParameterError(
            f"shape {item!r} lies outside the optimized-coordinate grid ±{half_width:g} rad"
        )
    return a1, a2
