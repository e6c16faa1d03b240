import sys

from btsynth_cli.main import main

sys.exit(main())
