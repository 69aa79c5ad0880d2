"""The FMU stage: ThreeLinkSwimmer co-simulation FMUs (FMI 2.0 and 3.0) from the generated C."""
