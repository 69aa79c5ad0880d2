def param_flags(regime):
    """--param NAME=VALUE for every configured parameter of a regime."""
    return " ".join(
        f"--param {k}={v}" for k, v in sorted(config["regimes"][regime].items())
    )
