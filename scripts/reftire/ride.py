"""One ride run: the half-car FMU on two instances of the road-mode tire FMU, driven by fmpy in
this process, and its comfort metrics (docs/ride.md).

    from reftire.ride import RideSetup, run, metrics, static_deflection

The master is a fixed-step loop over the communication points t_k = k H. At each point it reads
both tires' axle.Fz, sets them on the car, reads the car's hub outputs (front.hub.az depends
directly on front.axle.Fz: so it is read after the force is set, docs/half-car.md,
"Feedthrough") and sets them on the tires, then steps the car and both tires from t_k to t_k + H.
With the car's axle.extrapolation = 1 (the system files') each tire's hub.az is the car's
hub.az_mid, else hub.az (`hub_outputs`): the two pairs that make sense (docs/road.md,
"Co-simulation").
It is the Jacobi exchange of libcosim's fixed-step algorithm, with the tire-first order that the
feedthrough asks for. Every FMU call goes through fmpy's ctypes wrappers; the FMUs' log messages
are collected and end up in the error of a failed run.

The start: the car places itself in its static equilibrium on the tires' static deflections; the
tires start at the car's hub outputs at that equilibrium and settle their rings there
(init.equilibrium). `static_deflection` solves the road tire's deflection under an axle force with
the tire FMU itself, so a run starts at rest to about 1e-3 m/s^2 on the flat lead-in of its road.
"""

from __future__ import annotations

import ctypes
import math
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import comfort

AXLES = ("front", "rear")
HUB_SIGNALS = ("hub.x", "hub.z", "hub.vx", "hub.vz", "hub.ax", "hub.az")
TIRE_INPUTS = (*HUB_SIGNALS, "omega")


def hub_outputs(extrapolation: int) -> tuple[str, ...]:
    """The car's outputs (after the axle prefix) for the tire's HUB_SIGNALS: the same names, but
    hub.az_mid for hub.az when the car extrapolates its axle forces (axle.extrapolation = 1). The
    tire holds hub.az over a step: with the extrapolated force it needs the step's mid value for
    a second-order coupling; held, the plain hub.az (first order either way)."""
    return tuple("hub.az_mid" if s == "hub.az" and extrapolation == 1 else s for s in HUB_SIGNALS)
TIRE_OUTPUTS = ("axle.Fz", "axle.Fx", "axle.My", "contact.Fz", "contact.x", "contact.penetration", "road.z")
# The time series of a run: name -> (component, variable).
SERIES = {
    "seat_az": ("car", "seat.az"),
    "pitch_acc": ("car", "body.pitch_acceleration"),
    "axle_Fz_front": ("front", "axle.Fz"),
    "axle_Fz_rear": ("rear", "axle.Fz"),
}


class RunError(RuntimeError):
    """A run that failed: the message names the FMU call and the FMU's own messages."""


@dataclass(frozen=True)
class RideSetup:
    """What a run needs: the FMUs, the speed [m/s], the road file (both tires; its first lead_in
    metres ahead of the front hub flat, docs/ride.md "Roads"), the communication step H [s], the
    stop time [s] and the tire's parameters beyond the FMU's defaults {name: (type, value)}."""

    car_fmu: Path
    tire_fmu: Path
    speed: float
    road_file: str
    step: float
    stop: float
    tire: dict[str, tuple[str, object]] = field(default_factory=dict)


class _Unpacked:
    """An FMU extracted once per process (dask workers run many runs)."""

    cache: dict[Path, _Unpacked] = {}

    def __init__(self, path: Path):
        from fmpy import extract, read_model_description

        self.dir = extract(str(path), unzipdir=tempfile.mkdtemp(prefix="ride-fmu-"))
        self.md = read_model_description(self.dir)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.start = {v.name: v.start for v in self.md.modelVariables}

    @classmethod
    def of(cls, path: Path) -> _Unpacked:
        path = Path(path).resolve()
        if path not in cls.cache:
            if not path.exists():
                raise RunError(f"{path}: no such FMU")
            cls.cache[path] = cls(path)
        return cls.cache[path]


_LOGS: dict[str, list[str]] = {}  # instance name -> its log messages
_CALLBACKS = []


def _log(_env, instance, status, _category, message) -> None:
    label = ["OK", "WARNING", "DISCARD", "ERROR", "FATAL", "PENDING"][status] if 0 <= status < 6 else str(status)
    name = instance.decode("utf-8", "replace") if instance else ""
    _LOGS.setdefault(name, []).append(f"[{label}] {message.decode('utf-8', 'replace')}")


def _callbacks():
    """The process's one set of FMI callbacks. fmpy's C logger proxy formats the FMUs' printf-style
    messages; it keeps one logger per process, so the messages are told apart by instance name."""
    if not _CALLBACKS:
        from fmpy import calloc, free
        from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                               fmi2CallbackLoggerTYPE)
        from fmpy.logging import addLoggerProxy

        callbacks = fmi2CallbackFunctions()
        callbacks.logger = fmi2CallbackLoggerTYPE(_log)
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(ctypes.byref(callbacks))
        _CALLBACKS.append(callbacks)
    return _CALLBACKS[0]


class Instance:
    """One instance of an FMU: typed setters by name, the FMU's log kept for error messages."""

    def __init__(self, fmu: Path, name: str):
        from fmpy.fmi2 import FMU2Slave

        self.u = _Unpacked.of(fmu)
        self.name = name
        self.log: list[str] = []
        _LOGS[name] = self.log
        md = self.u.md
        self.slave = FMU2Slave(
            guid=md.guid, unzipDirectory=self.u.dir, modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.call("fmi2Instantiate", lambda: self.slave.instantiate(callbacks=_callbacks()))
        self.alive = True

    def error(self, what: str, e: Exception) -> RunError:
        messages = "; ".join(m for m in self.log if not m.startswith("[OK]"))
        return RunError(f"{self.name}: {what} failed ({e}){': ' + messages if messages else ''}")

    def call(self, what: str, f):
        try:
            return f()
        except Exception as e:  # fmpy raises FMICallException (or Exception on instantiate)
            raise self.error(what, e) from None

    def refs(self, names: Sequence[str]) -> list[int]:
        missing = [n for n in names if n not in self.u.vr]
        if missing:
            raise RunError(f"{self.name}: the FMU has no variables {missing}")
        return [self.u.vr[n] for n in names]

    def set(self, values: dict[str, tuple[str, object]]) -> None:
        for name, (kind, value) in values.items():
            ref = self.refs([name])
            setter = {"Real": self.slave.setReal, "Integer": self.slave.setInteger,
                      "Boolean": self.slave.setBoolean, "String": self.slave.setString}[kind]
            if kind == "String":
                value = str(value)
            self.call(f"setting {name} = {value!r}", lambda s=setter, r=ref, v=value: s(r, [v]))

    def free(self) -> None:
        if self.alive:
            self.alive = False
            try:
                self.slave.terminate()
            except Exception:
                pass
            self.slave.freeInstance()  # fmpy's freeInstance also closes its handle of the library


def static_axle_forces(car_fmu: Path, speed: float = 20.0, ring: dict | None = None) -> dict[str, float]:
    """The car's static axle forces front/rear.axle.Fz0 [N] (its calculated parameters)."""
    car = Instance(car_fmu, "car")
    try:
        car.set({"speed": ("Real", speed), **(ring or {})})
        car.call("fmi2SetupExperiment", lambda: car.slave.setupExperiment(startTime=0.0))
        car.call("fmi2EnterInitializationMode", car.slave.enterInitializationMode)
        car.call("fmi2ExitInitializationMode", car.slave.exitInitializationMode)
        refs = car.refs(["front.axle.Fz0", "rear.axle.Fz0"])
        front, rear = car.slave.getReal(refs)
        return {"front": front, "rear": rear}
    finally:
        car.free()


def settled_axle_force(tire_fmu: Path, deflection: float, tire: dict | None = None) -> float:
    """The road tire's settled axle.Fz [N] on the flat road (road.file empty) with the hub held at
    ring.r - deflection (init.equilibrium)."""
    t = Instance(tire_fmu, "statics")
    try:
        values = dict(tire or {})
        values.pop("road.file", None)
        t.set(values)
        r = float(values["ring.r"][1] if "ring.r" in values else t.u.start["ring.r"])
        t.call("fmi2SetupExperiment", lambda: t.slave.setupExperiment(startTime=0.0))
        t.call("fmi2EnterInitializationMode", t.slave.enterInitializationMode)
        t.set({"hub.z": ("Real", float(r) - deflection)})
        t.call("fmi2ExitInitializationMode", t.slave.exitInitializationMode)
        return t.slave.getReal(t.refs(["axle.Fz"]))[0]
    finally:
        t.free()


def static_deflection(tire_fmu: Path, axle_force: float, tire: dict | None = None, tol: float = 1e-8) -> float:
    """The deflection [m] at which the road tire's settled axle.Fz is axle_force [N], within tol
    [N]: the secant method from 15 and 20 mm (the force is smooth and monotonic in the deflection,
    docs/road.md "Statics")."""
    d0, d1 = 0.015, 0.020
    f0 = settled_axle_force(tire_fmu, d0, tire) - axle_force
    f1 = settled_axle_force(tire_fmu, d1, tire) - axle_force
    for _ in range(50):
        if abs(f1) <= tol:
            return d1
        if f1 == f0:
            break
        d0, f0, d1 = d1, f1, d1 - f1 * (d1 - d0) / (f1 - f0)
        if not (0.0 < d1 < 0.2):
            break
        f1 = settled_axle_force(tire_fmu, d1, tire) - axle_force
    raise RunError(f"static_deflection: no deflection gives axle.Fz = {axle_force} N (last {d1} m, off {f1} N)")


def run(setup: RideSetup, components: dict, record_inputs: bool = False, car_outputs: Sequence[str] = ()
        ) -> dict[str, np.ndarray]:
    """One run from 0 to setup.stop. components: the system's {name: (fmu, {variable: (type,
    value)})} (reftire.half_car_system `components`). Returns {"time": t_k, k = 0 .. n, and each
    SERIES}, and "car.<name>" for each of car_outputs; with record_inputs also "<tire>.<input>"
    (what was set on each tire before each step), "<tire>.init_inputs" (the hub inputs set in
    Initialization Mode, in the order of HUB_SIGNALS + omega) and "<tire>.<output>" for TIRE_OUTPUTS
    at each communication point."""
    h = setup.step
    n = round(setup.stop / h)
    if not (h > 0 and n >= 1 and math.isfinite(setup.stop)):
        raise RunError(f"run: step {h} s and stop {setup.stop} s give no steps")
    fmus = {"car": setup.car_fmu, "front": setup.tire_fmu, "rear": setup.tire_fmu}
    inst: dict[str, Instance] = {}
    try:
        for name in ("car", *AXLES):
            inst[name] = Instance(fmus[name], name)
        car = inst["car"]
        car.set(components["car"][1])
        car.call("fmi2SetupExperiment", lambda: car.slave.setupExperiment(startTime=0.0))
        car.call("fmi2EnterInitializationMode", car.slave.enterInitializationMode)
        car.call("fmi2ExitInitializationMode", car.slave.exitInitializationMode)
        tire_in = list(TIRE_INPUTS)
        init_inputs: dict[str, list[float]] = {}
        # Not set: the car's default (1, extrapolated).
        extrapolation = components["car"][1].get("axle.extrapolation", ("Integer", car.u.start["axle.extrapolation"]))[1]
        hub_names = hub_outputs(int(extrapolation))
        car_out = {a: car.refs([f"{a}.{s}" for s in hub_names] + [f"{a}.wheel.omega"]) for a in AXLES}
        for a in AXLES:
            t = inst[a]
            values = {k: v for k, v in components[a][1].items() if k not in tire_in}
            t.set(values)
            t.call("fmi2SetupExperiment", lambda t=t: t.slave.setupExperiment(startTime=0.0))
            t.call("fmi2EnterInitializationMode", t.slave.enterInitializationMode)
            hub = car.slave.getReal(car_out[a])
            init_inputs[a] = hub
            t.call("setting the hub inputs", lambda t=t, hub=hub: t.slave.setReal(t.refs(tire_in), hub))
            t.call("fmi2ExitInitializationMode", t.slave.exitInitializationMode)
        tire_in_refs = {a: inst[a].refs(tire_in) for a in AXLES}
        fz_ref = {a: inst[a].refs(["axle.Fz"]) for a in AXLES}
        car_fz = car.refs([f"{a}.axle.Fz" for a in AXLES])
        car_rec = car.refs(["seat.az", "body.pitch_acceleration"])
        more_refs = car.refs(list(car_outputs))
        more = np.empty((n + 1, len(more_refs)))
        extra = list(TIRE_OUTPUTS)
        extra_refs = {a: inst[a].refs(extra) for a in AXLES}
        out = np.empty((n + 1, 4))
        ins = {a: np.empty((n, len(tire_in))) for a in AXLES} if record_inputs else {}
        outs = {a: np.empty((n + 1, len(extra))) for a in AXLES} if record_inputs else {}
        front, rear = inst["front"].slave, inst["rear"].slave
        cs = car.slave
        get_f, get_r, get_c = front.getReal, rear.getReal, cs.getReal

        def sample(k: int) -> None:
            out[k, :2] = get_c(car_rec)
            out[k, 2] = get_f(fz_ref["front"])[0]
            out[k, 3] = get_r(fz_ref["rear"])[0]
            if more_refs:
                more[k] = get_c(more_refs)
            if record_inputs:
                for a in AXLES:
                    outs[a][k] = inst[a].slave.getReal(extra_refs[a])

        sample(0)
        for k in range(n):
            t0 = k * h
            cs.setReal(car_fz, [out[k, 2], out[k, 3]])
            hub_f, hub_r = get_c(car_out["front"]), get_c(car_out["rear"])
            front.setReal(tire_in_refs["front"], hub_f)
            rear.setReal(tire_in_refs["rear"], hub_r)
            if record_inputs:
                ins["front"][k], ins["rear"][k] = hub_f, hub_r
            for name, s in (("car", cs), ("front", front), ("rear", rear)):
                try:
                    s.doStep(currentCommunicationPoint=t0, communicationStepSize=h)
                except Exception as e:
                    raise inst[name].error(f"fmi2DoStep at t = {t0:.6g} s", e) from None
            sample(k + 1)
        bad = ~np.isfinite(out)
        if bad.any():
            k, j = np.argwhere(bad)[0]
            raise RunError(f"{list(SERIES)[j]} is not finite at t = {k * h} s")
        result = {"time": np.arange(n + 1) * h}
        result.update({name: out[:, j] for j, name in enumerate(SERIES)})
        result.update({f"car.{name}": more[:, j] for j, name in enumerate(car_outputs)})
        for a in AXLES:
            if record_inputs:
                result[f"{a}.init_inputs"] = np.array(init_inputs[a])
                result.update({f"{a}.{s}": ins[a][:, j] for j, s in enumerate(tire_in)})
                result.update({f"{a}.{s}": outs[a][:, j] for j, s in enumerate(extra)})
        return result
    finally:
        for i in inst.values():
            i.free()


def metrics(series: dict[str, np.ndarray], t_start: float) -> dict[str, float]:
    """ISO 2631-1 metrics of a run over t >= t_start (reftire.comfort): the filters run from
    t = 0 (the car at rest), the integrals over the window. Peak axle forces over the whole run."""
    t = series["time"]
    fs = comfort.sample_rate(t)
    seat_w = comfort.weight(series["seat_az"], fs, comfort.WK)
    pitch_w = comfort.weight(series["pitch_acc"], fs, comfort.WE)
    m = t >= t_start - 1e-9 * (t[1] - t[0])
    if m.sum() < 2:
        raise RunError(f"the metrics' window from t = {t_start} s is empty (the run ends at {t[-1]} s)")
    tw = t[m]
    return {
        "wk_rms": comfort.rms(tw, seat_w[m]),
        "we_rms": comfort.rms(tw, pitch_w[m]),
        "vdv": comfort.vdv(tw, seat_w[m]),
        "crest": comfort.crest_factor(tw, seat_w[m]),
        "peak_axle_Fz_front": float(np.max(series["axle_Fz_front"])),
        "peak_axle_Fz_rear": float(np.max(series["axle_Fz_rear"])),
    }


def psd(x: np.ndarray, fs: float, segment: int) -> tuple[np.ndarray, np.ndarray]:
    """One-sided power spectral density [unit^2/Hz] of x by Welch's method: Hann windows of
    `segment` samples, half overlapping, mean removed per segment. Returns (f, P)."""
    x = np.asarray(x, dtype=float)
    segment = min(segment, len(x))
    w = np.hanning(segment)
    scale = 1.0 / (fs * np.sum(w * w))
    starts = range(0, len(x) - segment + 1, max(1, segment // 2))
    p = np.zeros(segment // 2 + 1)
    count = 0
    for s in starts:
        seg = x[s : s + segment]
        spec = np.abs(np.fft.rfft(w * (seg - seg.mean()))) ** 2 * scale
        spec[1 : (segment + 1) // 2] *= 2.0
        p += spec
        count += 1
    return np.fft.rfftfreq(segment, 1.0 / fs), p / max(count, 1)

