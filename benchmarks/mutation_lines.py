"""The --lines option both mutation runs share: which source lines to mutate."""


def line_filter(text: str):
    """The predicate of a --lines value (A-B, A- or A, comma-separated); ValueError if bad."""
    spans = []
    for part in text.split(","):
        first, dash, last = part.partition("-")
        if not (first.isdigit() and (last.isdigit() or not last)):
            raise ValueError(
                f"--lines {text!r}: expected A-B, A- or A (line numbers), comma-separated"
            )
        spans.append((int(first), int(last) if last else int(first) if not dash else None))
    return lambda line: any(a <= line and (b is None or line <= b) for a, b in spans)
