"""Symbolic derivation."""
