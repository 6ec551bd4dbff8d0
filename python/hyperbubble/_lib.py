"""The C library, loaded once with ctypes: prototypes, struct layouts, GSL's error handler.

ctypes releases the GIL for every call into a CDLL, so solves run in parallel across Python
threads; nothing in C calls back into Python.  The struct layouts mirror src/lib/hyperbubble.h
and src/lib/hb_model.h (HB_MODEL_ABI_VERSION 2), which the tests check against the library.
"""
import ctypes
import os

from . import _paths

c_double_p = ctypes.POINTER(ctypes.c_double)


class HbParamInfo(ctypes.Structure):
    _fields_ = [("name", ctypes.c_char_p), ("unit", ctypes.c_char_p),
                ("description", ctypes.c_char_p), ("default_value", ctypes.c_double),
                ("min_value", ctypes.c_double), ("max_value", ctypes.c_double)]


_DOMAIN_FN = ctypes.CFUNCTYPE(None, c_double_p, c_double_p, c_double_p)
_SHEAR_FN = ctypes.CFUNCTYPE(ctypes.c_double, c_double_p)


class HbModel(ctypes.Structure):
    _fields_ = [("abi_version", ctypes.c_int), ("name", ctypes.c_char_p),
                ("description", ctypes.c_char_p), ("reference", ctypes.c_char_p),
                ("law", ctypes.c_char_p), ("method", ctypes.c_char_p),
                ("spec_path", ctypes.c_char_p), ("spec_sha256", ctypes.c_char_p),
                ("verified_rel_error", ctypes.c_double), ("n_params", ctypes.c_int),
                ("params", ctypes.POINTER(HbParamInfo)), ("shear_modulus", _SHEAR_FN),
                ("domain", _DOMAIN_FN), ("elastic", ctypes.c_void_p),
                ("elastic_d2", ctypes.c_void_p), ("stress", ctypes.c_void_p),
                ("elastic_dp", ctypes.c_void_p)]


MODEL_ABI_VERSION = 2
MAX_PARAMS = 8
RECORD_SERIES, RECORD_EVENTS = 1, 2
ERRLEN = 1024


def _load():
    path = os.environ.get("HB_LIBRARY") or _paths.LIBRARY
    try:
        lib = ctypes.CDLL(path)
    except OSError as exc:
        raise ImportError(f"hyperbubble: cannot load the C library {path}: {exc}") from None
    vp, sz, cp, ci = ctypes.c_void_p, ctypes.c_size_t, ctypes.c_char_p, ctypes.c_int
    protos = {
        "hb_version": (cp, []),
        "hb_status_name": (cp, [ci]),
        "hb_scene_load": (ci, [cp, ctypes.POINTER(vp), cp, sz]),
        "hb_scene_load_string": (ci, [cp, cp, ctypes.POINTER(vp), cp, sz]),
        "hb_scene_set": (ci, [vp, cp, cp, sz]),
        "hb_scene_free": (None, [vp]),
        "hb_scene_name": (cp, [vp]),
        "hb_scene_sha256": (cp, [vp]),
        "hb_solver_alloc": (ci, [vp, ctypes.c_uint, ctypes.POINTER(vp), cp, sz]),
        "hb_solver_set_output_times": (ci, [vp, c_double_p, sz, cp, sz]),
        "hb_solver_run": (ci, [vp]),
        "hb_solver_free": (None, [vp]),
        "hb_solver_summary": (vp, [vp]),
        "hb_solver_series_length": (sz, [vp]),
        "hb_solver_series": (vp, [vp]),
        "hb_solver_event_count": (sz, [vp]),
        "hb_solver_events": (vp, [vp]),
        "hb_summary_write_json": (ci, [vp, vp, ctypes.c_double]),
        "hb_analyze": (ci, [vp, vp, cp, sz]),
        "hb_analysis_write_json": (ci, [vp, vp, vp]),
        "hb_model_count": (sz, []),
        "hb_model_at": (ctypes.POINTER(HbModel), [sz]),
        "hb_model_find": (ctypes.POINTER(HbModel), [cp]),
        "hb_elastic_eval": (ci, [ctypes.POINTER(HbModel), c_double_p, sz, c_double_p, c_double_p,
                                 c_double_p, cp, sz]),
        "gsl_set_error_handler_off": (vp, []),
    }
    for name, (res, args) in protos.items():
        f = getattr(lib, name)
        f.restype, f.argtypes = res, args
    # GSL's default handler aborts the process; the library checks every GSL return code itself
    # and never touches the (process-wide) handler, so the host switches it off, once, here.
    lib.gsl_set_error_handler_off()
    return lib


lib = _load()

# libc, for open_memstream: the library's JSON writers take a FILE *
_libc = ctypes.CDLL(None)
_libc.open_memstream.restype = ctypes.c_void_p
_libc.open_memstream.argtypes = [ctypes.POINTER(ctypes.c_void_p), ctypes.POINTER(ctypes.c_size_t)]
_libc.fclose.argtypes = [ctypes.c_void_p]
_libc.free.argtypes = [ctypes.c_void_p]


def write_to_string(writer, *args):
    """Call writer(*args, FILE *) on a memory stream (or writer(*args) with fp placed by the
    caller through the `fp` marker) and return the text written."""
    buf, size = ctypes.c_void_p(), ctypes.c_size_t()
    fp = _libc.open_memstream(ctypes.byref(buf), ctypes.byref(size))
    if not fp:
        raise MemoryError("open_memstream failed")
    try:
        rc = writer(*[fp if a is FP else a for a in args])
    finally:
        _libc.fclose(fp)
    try:
        text = ctypes.string_at(buf, size.value).decode("utf-8", "replace")
    finally:
        _libc.free(buf)
    if rc != 0:
        raise OSError(f"hyperbubble: writing JSON failed ({rc})")
    return text


FP = object()  # marks where write_to_string puts the FILE *


def errbuf():
    return ctypes.create_string_buffer(ERRLEN)


def decode(b):
    return b.decode("utf-8", "replace") if b is not None else ""
