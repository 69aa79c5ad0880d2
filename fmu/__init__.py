"""The FMU stage: ThreeLinkSwimmer FMUs (FMI 2.0 CS + ME, FMI 3.0 CS) from the generated C."""
