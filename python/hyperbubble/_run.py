"""hb.run and hb.analyze: one solve (or analysis) of a scene through the library."""
import ctypes
import functools
import json

import numpy as np

from ._lib import lib, errbuf, decode, write_to_string, FP, ERRLEN, RECORD_SERIES, RECORD_EVENTS
from ._scene import Scene, SceneError

# hb_sample and hb_event of hyperbubble.h
SAMPLE_DTYPE = np.dtype([(n, "<f8") for n in
                         ("t", "R", "Rdot", "Rddot", "pB", "pinf", "E", "p_emit", "T_wall",
                          "T_centre", "wall_vapour")])
EVENT_DTYPE = np.dtype({"names": ["kind", "t", "R"], "formats": ["<i4", "<f8", "<f8"],
                        "offsets": [0, 8, 16], "itemsize": 24})


def _scene_arg(scene, fn="run"):
    if not isinstance(scene, Scene):
        raise TypeError(f"scene: expected a hyperbubble.Scene, got {type(scene).__name__}")
    return scene._handle


class _Solver:
    """Owns one hb_solver (and keeps its scene alive); the arrays of a Result are read-only
    views of the solver's memory, which lives as long as any of them.  When the last of them
    goes, the solver returns to its scene's pool for the next hb.run."""
    __slots__ = ("ptr", "handle", "record", "own_times")
    POOL = 8  # idle solvers kept per scene and record flags

    def __init__(self, handle, record):
        self.handle = handle
        self.record = record
        self.ptr = None
        pool = handle.pools.get(record)
        if pool:
            try:
                self.ptr, self.own_times = pool.pop()
                return
            except IndexError:  # another thread took the last one
                pass
        out = ctypes.c_void_p()
        err = errbuf()
        rc = lib.hb_solver_alloc(handle.ptr, record, ctypes.byref(out), err, ERRLEN)
        if rc != 0:
            if rc == 3:
                raise MemoryError(decode(err.value) or "hyperbubble: out of memory")
            raise SceneError(decode(err.value) or f"hyperbubble: cannot set up the solver ({rc})")
        self.ptr = out.value
        self.own_times = False

    def __del__(self):
        ptr, self.ptr = self.ptr, None
        if ptr:
            try:
                pool = self.handle.pools.setdefault(self.record, [])
                if len(pool) < self.POOL:
                    pool.append((ptr, self.own_times))
                    return
            except (AttributeError, TypeError):  # interpreter shutdown
                pass
            lib.hb_solver_free(ptr)


class _View:
    """An __array_interface__ over C memory owned by `owner` (read-only)."""

    def __init__(self, ptr, n, dtype, owner):
        self.owner = owner
        self.__array_interface__ = {"shape": (n,), "typestr": f"|V{dtype.itemsize}",
                                    "descr": dtype.descr, "data": (ptr, True), "version": 3}


def _records(solver, count_fn, ptr_fn, dtype):
    n = count_fn(solver.ptr)
    if n == 0:
        a = np.empty(0, dtype)
        a.flags.writeable = False
        return a
    return np.asarray(_View(ptr_fn(solver.ptr), n, dtype, solver)).view(dtype)


class Events:
    """Located extrema of R for t > 0 (roots of Rdot): arrays `kind` (-1 minimum, +1 maximum),
    `t` (s) and `R` (m) in time order; `t_min`, `R_min`, `t_max`, `R_max` select one kind."""

    def __init__(self, rec):
        self._rec = rec
        self.kind, self.t, self.R = rec["kind"], rec["t"], rec["R"]

    def __len__(self):
        return len(self.t)

    @functools.cached_property
    def _is_min(self):
        return self.kind == -1

    @property
    def t_min(self):
        return self.t[self._is_min]

    @property
    def R_min(self):
        return self.R[self._is_min]

    @property
    def t_max(self):
        return self.t[~self._is_min]

    @property
    def R_max(self):
        return self.R[~self._is_min]

    def __repr__(self):
        return f"<hyperbubble.Events: {int(self._is_min.sum())} minima, " \
               f"{int((~self._is_min).sum())} maxima>"


class Result:
    """The outcome of hb.run.  `status` is the library's name ("ok", "step_size_underflow",
    ...); the arrays t, R, Rdot, Rddot, pB, pinf, E, p_emit (SI units) are read-only views
    of the solver's series; `summary` is the dict of `hyperbubble run`'s JSON; `events` the
    located minima and maxima."""

    def __init__(self, solver, status):
        self._solver = solver
        self.status = status

    @property
    def ok(self):
        return self.status == "ok"

    @functools.cached_property
    def series(self):
        """The series as one structured array (fields t, R, Rdot, Rddot, pB, pinf, E, p_emit,
        T_wall, T_centre, wall_vapour)."""
        return _records(self._solver, lib.hb_solver_series_length, lib.hb_solver_series,
                        SAMPLE_DTYPE)

    t = property(lambda self: self.series["t"], doc="time, s")
    R = property(lambda self: self.series["R"], doc="radius, m")
    Rdot = property(lambda self: self.series["Rdot"], doc="wall velocity, m/s")
    Rddot = property(lambda self: self.series["Rddot"], doc="wall acceleration, m/s^2")
    pB = property(lambda self: self.series["pB"], doc="bubble pressure (2.13), Pa")
    pinf = property(lambda self: self.series["pinf"], doc="far-field pressure, Pa")
    E = property(lambda self: self.series["E"], doc="elastic term E(R/R0), Pa")
    p_emit = property(lambda self: self.series["p_emit"], doc="emitted pressure, Pa")
    T_wall = property(lambda self: self.series["T_wall"],
                      doc="gas temperature at the wall, K (thermal scenes; else 0)")
    T_centre = property(lambda self: self.series["T_centre"],
                        doc="gas temperature at the centre, K (thermal scenes; else 0)")
    wall_vapour = property(lambda self: self.series["wall_vapour"],
                           doc="vapour mass fraction at the wall (thermal.mass_transfer; else 0)")

    @functools.cached_property
    def summary(self):
        """The run's summary with the keys and numbers of `hyperbubble run`'s JSON."""
        return json.loads(write_to_string(lib.hb_summary_write_json, self._solver.ptr, FP, -1.0))

    @property
    def message(self):
        return self.summary["message"]

    @functools.cached_property
    def events(self):
        return Events(_records(self._solver, lib.hb_solver_event_count, lib.hb_solver_events,
                               EVENT_DTYPE))

    def __repr__(self):
        return f"<hyperbubble.Result {self.status}: {len(self.series)} samples>"


def _times_arg(times):
    try:
        a = np.asarray(times, dtype=np.float64)
    except (TypeError, ValueError):
        raise TypeError(f"times: expected a 1-d array of numbers, got {type(times).__name__}") \
            from None
    if a.ndim != 1:
        raise ValueError(f"times: expected a 1-d array, got shape {a.shape}")
    if a.size == 0:
        raise ValueError("times: must not be empty (times=None gives the solver's own steps)")
    return a if a.flags.c_contiguous else a.copy(order="C")


_STATUS = {}


def _status_name(code):
    name = _STATUS.get(code)
    if name is None:
        name = _STATUS[code] = decode(lib.hb_status_name(code))
    return name


def run(scene, times=None, *, series=True, events=True):
    """Solve `scene` from t = 0 to solve.t_end.

    times: None (the series at the scene's output.times, else at every accepted step) or a
    1-d increasing array of times in [0, t_end] (s), evaluated on the dense output.
    series / events: record the time series / the located extrema (False skips the work).
    A numerical failure is a status of the Result, never an exception; a bad argument raises
    TypeError or ValueError naming it.  The GIL is released while the library solves.
    """
    handle = _scene_arg(scene)
    tarr = None
    if times is not None:
        tarr = _times_arg(times)
        series = True
    record = (RECORD_SERIES if series else 0) | (RECORD_EVENTS if events else 0)
    solver = _Solver(handle, record)
    if tarr is not None or solver.own_times:
        err = errbuf()
        n = 0 if tarr is None else tarr.size
        data = None if tarr is None else tarr.ctypes.data_as(ctypes.POINTER(ctypes.c_double))
        rc = lib.hb_solver_set_output_times(solver.ptr, data, n, err, ERRLEN)
        if rc != 0:
            raise (MemoryError if rc == 3 else ValueError)(decode(err.value))
        solver.own_times = n > 0
    return Result(solver, _status_name(lib.hb_solver_run(solver.ptr)))


def analyze(scene):
    """Linear frequencies, equilibria, stability and the collapse estimate of `scene`: the dict
    of `hyperbubble analyze`'s JSON."""
    handle = _scene_arg(scene, "analyze")
    buf = (ctypes.c_double * 1024)()  # room for hb_analysis (about 450 bytes)
    err = errbuf()
    rc = lib.hb_analyze(handle.ptr, buf, err, ERRLEN)
    if rc != 0:
        raise SceneError(decode(err.value))
    return json.loads(write_to_string(lib.hb_analysis_write_json, handle.ptr, buf, FP))
