"""The half-car system (the half-car FMU on two instances of the road-mode tire FMU) as system
files, from one source of truth.

    .venv/bin/python scripts/half_car_system.py           # (re)write systems/half-car/*
    .venv/bin/python scripts/half_car_system.py --check   # exit 1 if the committed files are stale
    .venv/bin/python scripts/half_car_system.py --pack    # also target/ssp/half_car.ssp and
                                                          # target/osp/half-car/ (files + FMUs)

Components: `car` (half_car.fmu), `front` and `rear` (both ref_tire_road.fmu, one FMU file, two
instances). Each tire gets its axle's hub outputs (hub.x, hub.z, hub.vx, hub.vz, hub.ax, hub.az_mid ->
hub.az, wheel.omega -> omega) and returns axle.Fz to the car's front.axle.Fz / rear.axle.Fz. The car
extrapolates both axle forces (axle.extrapolation = 1) and gives each tire the hub acceleration
predicted for the middle of the step: second order in H, as the road-mode quarter car (docs/road.md,
"Co-simulation"; docs/half-car.md, "Coupling step"). Both tires
read the same road file (`road.file`; empty = the flat road, as committed: the car then stays at
rest, a check of the start). The files are written by scripts/reftire/system.py, as the quarter
car's (scripts/cosim_system.py).

The start, in the system files, is the initialization exchange (docs/half-car.md, "Start on any
road"): the car's init.from_tires; its front/rear.init.Fz (the static axle forces) go to the
tires' init.Fz, each tire settles on its own road at the hub height where it carries that force,
and its init.hub.z goes back to the car's front/rear.init.hub.z. No deflection, road height or
hub height is set: any road (set both tires' road.file), any tire or car parameters. The tires'
input start values hub.x = body.a and -body.b, hub.vx = speed and omega = speed / ring.r are the
car's outputs (the geometry and the speed).

The study's fmpy master (reftire.ride) uses components(from_tires=False): the car placed on the
road tire's static deflections (front/rear.tire.static_deflection, solved with the tire FMU by
`static_deflection` in reftire.ride; tests/python/test_ride.py checks STATIC_DEFLECTION against
it) on a road that starts at height 0, the tires' hub.z at ring.r - deflection.

`components(...)` gives the same description for another speed, road or tire: the ride study
(reftire.ride_study) runs every point of its grid from it. scripts/half_car_system.py is the command.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

from . import ride
from .fmu import ROOT, half_car_description, road_tire_description
from .system import Components, System

SYSTEM_DIR = ROOT / "systems" / "half-car"
FMU_DIR = ROOT / "target" / "fmu"
SSP_OUT = ROOT / "target" / "ssp" / "half_car.ssp"
OSP_OUT_DIR = ROOT / "target" / "osp" / "half-car"
CAR_FMU, TIRE_FMU = "half_car.fmu", "ref_tire_road.fmu"
AXLES = ("front", "rear")

# s: the communication step. The half car is exact for held or extrapolated axle forces and the
# tire substeps at its contact.h = 2.5e-4 s; what H sets is the coupling error, second order in H
# with the extrapolation: at 1 ms the body modes are those of 1e-4 s to the spectral bin and a_w
# is 0.2 % off its H -> 0 limit (docs/ride.md, "Step"; docs/half-car.md, "Coupling step").
STEP = 1e-3
STOP = 2.0  # s: the default experiment (the study sets its own stop per run)
SPEED = 20.0  # m/s: the half car's default

# The tires' defaults that the car must copy (ring.m = 2 pi r rho A in the car's own order of
# operations, as scripts/cosim_system.py does for the quarter car).
TIRE = road_tire_description()
CAR = half_car_description()
GRAVITY = TIRE.start("gravity")

# The standing road tire's static deflections under the car's static axle forces (3598.32 N and
# 2895.27 N for the defaults), measured with the tire FMU: the settled axle.Fz at ring.r -
# deflection is the axle force to 1e-8 N. The study's master places the car on these (the car's
# own start values are the same tire's rolling at 20 m/s, 17.889 / 15.325 mm; the system files
# use neither: init.from_tires).
STATIC_DEFLECTION = {"front": 0.01789336055602892, "rear": 0.015327824362155783}

HUB_SIGNALS = ("hub.x", "hub.z", "hub.vx", "hub.vz", "hub.ax", "hub.az")  # the tire's hub inputs
# 1: the car extrapolates both axle forces, and each tire's hub.az is the car's hub.az_mid.
EXTRAPOLATION = 1


def ring_mass(r: float, rho: float, a: float) -> float:
    return 2.0 * math.pi * r * rho * a


def components(
    speed: float = SPEED,
    road_file: str = "",
    deflection: dict[str, float] | None = None,
    tire: dict[str, tuple[str, object]] | None = None,
    extrapolation: int = EXTRAPOLATION,
    from_tires: bool = False,
) -> Components:
    """The system's components for a speed [m/s], a road file (both tires; "" = flat), the static
    deflections [m] of the tire (default: STATIC_DEFLECTION), tire parameters {name: (type,
    value)} beyond the FMU's defaults (a parameter file's) and the car's axle.extrapolation (0: the
    axle forces held, and a master gives the tires the plain hub.az; reftire.ride.hub_outputs).
    from_tires: the start from the initialization exchange (the system files): the car's
    init.from_tires, each tire settling under the car's static axle force (init.Fz) and the car
    taking its start height (init.hub.z); no deflection or road height is set, and `deflection`
    is not used. Without it (the study's fmpy master), the car places itself on `deflection`."""
    deflection = STATIC_DEFLECTION if deflection is None else deflection
    tire = dict(tire or {})
    start = {n: (tire[n][1] if n in tire else TIRE.start(n)) for n in ("ring.r", "ring.rho", "ring.A")}
    r = float(start["ring.r"])
    car: dict[str, tuple[str, object]] = {
        "speed": ("Real", float(speed)),
        "ring.m": ("Real", ring_mass(r, float(start["ring.rho"]), float(start["ring.A"]))),
        "ring.r": ("Real", r),
        "gravity": ("Real", GRAVITY),
        "init.equilibrium": ("Boolean", True),
        "axle.extrapolation": ("Integer", int(extrapolation)),
    }
    if from_tires:
        car["init.from_tires"] = ("Boolean", True)
    else:
        for axle in AXLES:
            car[f"{axle}.tire.static_deflection"] = ("Real", float(deflection[axle]))
            car[f"{axle}.road.z0"] = ("Real", 0.0)
    out: Components = {"car": (CAR_FMU, car)}
    hub_x = {"front": CAR.start("body.a"), "rear": -CAR.start("body.b")}
    for axle in AXLES:
        values: dict[str, tuple[str, object]] = dict(tire)
        values.update(
            {
                "gravity": ("Real", GRAVITY),
                "init.equilibrium": ("Boolean", True),
                "road.file": ("String", road_file),
                # Input start values: the car's outputs at its equilibrium.
                "hub.x": ("Real", float(hub_x[axle])),
                "hub.vx": ("Real", float(speed)),
                "omega": ("Real", float(speed) / r),
            }
        )
        if not from_tires:
            values["hub.z"] = ("Real", r - float(deflection[axle]))
        out[axle] = (TIRE_FMU, values)
    return out


# The car's output for each tire input: the same name, but hub.az_mid for hub.az.
CAR_HUB_OUTPUTS = dict(zip(HUB_SIGNALS, ride.hub_outputs(EXTRAPOLATION)))
CONNECTIONS = [(("car", f"{axle}.{CAR_HUB_OUTPUTS[s]}"), (axle, s)) for axle in AXLES for s in HUB_SIGNALS]
CONNECTIONS += [(("car", f"{axle}.wheel.omega"), (axle, "omega")) for axle in AXLES]
CONNECTIONS += [((axle, "axle.Fz"), ("car", f"{axle}.axle.Fz")) for axle in AXLES]
# The initialization exchange: each tire settles under the car's static axle force and the car
# takes the height it settled at (docs/half-car.md, "Start on any road").
INIT_CONNECTIONS = [(("car", f"{axle}.init.Fz"), (axle, "init.Fz")) for axle in AXLES]
INIT_CONNECTIONS += [((axle, "init.hub.z"), ("car", f"{axle}.init.hub.z")) for axle in AXLES]
CONNECTIONS += INIT_CONNECTIONS

EXTRA_OUTPUTS = {
    "car": ["front.hub.az", "rear.hub.az", "seat.az", "body.z", "body.az", "body.pitch", "body.pitch_acceleration", "front.suspension.F",
            "rear.suspension.F"],
    "front": ["axle.Fx", "contact.Fz", "contact.penetration", "road.z"],
    "rear": ["axle.Fx", "contact.Fz", "contact.penetration", "road.z"],
}


def system(comps: Components | None = None) -> System:
    return System(
        name="half-car",
        description="Half car (pitch plane) on two road-mode REF tires, one FMU, two instances",
        generator="scripts/half_car_system.py",
        components=components(from_tires=True) if comps is None else comps,
        connections=CONNECTIONS,
        extra_outputs=EXTRA_OUTPUTS,
        descriptions={"car": half_car_description, "front": road_tire_description, "rear": road_tire_description},
        step=STEP,
        stop=STOP,
        system_dir=SYSTEM_DIR,
        ssp_out=SSP_OUT,
        osp_out_dir=OSP_OUT_DIR,
        build_hint="`cargo run --release -p fmu-build -- --model half-car` and `... --model ref-tire-road`",
    )


SYSTEM = system()


def main(argv=None) -> int:
    return SYSTEM.main(argv, __doc__, ROOT, FMU_DIR)


if __name__ == "__main__":
    sys.exit(main())
