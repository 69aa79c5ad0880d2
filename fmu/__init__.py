"""The FMU stage: ThreeLinkSwimmer FMUs (FMI 2.0 and 3.0, CS and ME) from the generated C."""
