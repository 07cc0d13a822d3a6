"""`python3 -m vtkbtf`: the command line of vtkbtf.cli."""

import sys

from vtkbtf.cli import main

if __name__ == "__main__":
    sys.exit(main())
