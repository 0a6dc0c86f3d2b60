import sys

from thermscout.cli import main

sys.exit(main())
