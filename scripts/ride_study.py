#!/usr/bin/env python3
"""The ride study: the command of reftire.ride_study, which says what it runs and writes
(docs/ride.md).

    .venv/bin/python scripts/ride_study.py --speeds 10,20,30 --classes A,B,C \\
        --variants params/195-70R14-*.json --out results/ride
"""

import sys

from reftire.ride_study import main

if __name__ == "__main__":
    sys.exit(main())
