# Documentation of the software every rule uses: the pinned Python environment of this
# repository (uv.lock, exported with hashes to requirements.txt). The workflow runs in that
# environment directly (`uv run snakemake`); conda is never required.
channels: []
dependencies:
  - python=3.11
  - pip
  - pip:
      - -r ../../requirements.txt
      - -e ../..
