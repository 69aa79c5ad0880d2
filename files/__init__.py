"""Results files: atomic writing that never replaces what is not a regular file, a recorded
provenance of every file swimgeom writes, checks that a file is what it claims to be, and the
progress lines long steps print."""
