import sys

from swimgeom.cli import main

sys.exit(main())
