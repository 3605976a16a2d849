#!/usr/bin/env python3
"""The half-car system files (systems/half-car/): the command of reftire.half_car_system, which
says what they hold.

    .venv/bin/python scripts/half_car_system.py           # (re)write systems/half-car/*
    .venv/bin/python scripts/half_car_system.py --check   # exit 1 if the committed files are stale
    .venv/bin/python scripts/half_car_system.py --pack    # also target/ssp/half_car.ssp and
                                                          # target/osp/half-car/ (files + FMUs)
"""

import sys

from reftire.half_car_system import main

if __name__ == "__main__":
    sys.exit(main())
