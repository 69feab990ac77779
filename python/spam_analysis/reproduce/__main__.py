"""python3 -m spam_analysis.reproduce: the command spam-reproduce (module cli)."""
import sys

from .cli import main

if __name__ == "__main__":
    sys.exit(main())
