"""Results files: atomic writing that never replaces what is not a regular file, a recorded
provenance of every file swimgeom writes, and checks that a file is what it claims to be."""
