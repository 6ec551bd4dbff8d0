"""hb.Scene: a scene validated by the library's own loader (hb_scene_load*)."""
import copy
import ctypes
import os
import re
import tomllib

from . import _toml
from ._lib import lib, errbuf, decode, ERRLEN


class SceneError(ValueError):
    """An invalid scene; str(e) is the library's message (FILE:LINE:COL: key 'a.b': ...)."""


_DICT = "<dict>"
# text made from a dict has no lines a user wrote: "<dict>:3:1: key" -> "<dict>: key"
_DICT_POS = re.compile(r"^<dict>:\d+:\d+: ")


class _Handle:
    """Owns one hb_scene.  A scene is never changed once built (Scene.set builds a new one),
    so any number of threads may solve it while another thread calls set."""
    __slots__ = ("ptr", "pools", "__weakref__")

    def __init__(self, ptr):
        self.ptr = ptr
        # record flags -> [(hb_solver *, has own output times)]: solvers of this scene that no
        # Result uses any more, reused by hb.run (allocating one costs about as much as the
        # Python side of a call)
        self.pools = {}

    def __del__(self):
        if self.ptr:
            for pool in self.pools.values():
                while pool:
                    lib.hb_solver_free(pool.pop()[0])
            lib.hb_scene_free(self.ptr)
            self.ptr = None


def _fail(rc, err):
    msg = decode(err.value)
    msg = _DICT_POS.sub(_DICT + ": ", msg)
    if rc == 3:
        raise MemoryError(msg or "hyperbubble: out of memory")
    return SceneError(msg or f"hyperbubble: scene error {rc}")


def _build(source, overrides):
    out = ctypes.c_void_p()
    err = errbuf()
    if source[0] == "path":
        rc = lib.hb_scene_load(os.fsencode(source[1]), ctypes.byref(out), err, ERRLEN)
    else:
        rc = lib.hb_scene_load_string(source[1].encode(), _DICT.encode(), ctypes.byref(out),
                                      err, ERRLEN)
    if rc != 0:
        raise _fail(rc, err)
    h = _Handle(out.value)
    for a in overrides:
        rc = lib.hb_scene_set(h.ptr, a.encode(), err, ERRLEN)
        if rc != 0:
            raise _fail(rc, err)
    return h


def _assign(data, dotted, value):
    parts = dotted.split(".")
    d = data
    for p in parts[:-1]:
        nxt = d.get(p)
        if not isinstance(nxt, dict):
            nxt = d[p] = {}
        d = nxt
    d[parts[-1]] = value


class Scene:
    """A validated scene.  Build one with Scene.load(path) or Scene.from_dict(d)."""

    def __init__(self, *_a, **_k):
        raise TypeError("use hyperbubble.Scene.load(path) or hyperbubble.Scene.from_dict(d)")

    @classmethod
    def _make(cls, source, data):
        self = object.__new__(cls)
        self._source = source
        self._data = data
        self._overrides = []  # "key=literal", applied in order
        self._handle = _build(source, [])
        return self

    @classmethod
    def load(cls, path):
        """Load and validate a scene file (docs/scene-format.md).  Raises SceneError."""
        if not isinstance(path, (str, os.PathLike)):
            raise TypeError(f"path: expected a str or os.PathLike, got {type(path).__name__}")
        path = os.fspath(path)
        if isinstance(path, bytes):
            path = os.fsdecode(path)
        self = cls._make(("path", path), None)
        return self

    @classmethod
    def from_dict(cls, d):
        """A scene from a dict of the same schema as the TOML file, validated by the same C
        code; errors read "<dict>: key 'a.b': ...".  Relative paths (forcing.file) are taken
        from the current directory."""
        if not isinstance(d, dict):
            raise TypeError(f"d: expected a dict, got {type(d).__name__}")
        text = _toml.dumps(d)
        return cls._make(("text", text), tomllib.loads(text))

    def set(self, key, value):
        """Override one key ("forcing.amplitude", 5e6), validated at once like `--set`: on
        error SceneError is raised and the scene is left as it was.  Runs already started
        keep the scene they started with."""
        if not isinstance(key, str):
            raise TypeError(f"key: expected a str, got {type(key).__name__}")
        if not key or "=" in key:
            raise ValueError(f"key: expected a dotted scene key like 'forcing.amplitude', "
                             f"got {key!r}")
        lit = _toml.value(value, key)
        assignment = f"{key}={lit}"
        self._handle = _build(self._source, self._overrides + [assignment])
        self._overrides.append(assignment)
        return self

    def to_toml(self):
        """The scene as TOML text: the file's (or dict's) tables with the overrides applied."""
        if self._data is None:
            with open(self._source[1], "rb") as f:
                base = tomllib.load(f)
        else:
            base = copy.deepcopy(self._data)
        for a in self._overrides:
            k, _, lit = a.partition("=")
            _assign(base, k, tomllib.loads("v = " + lit)["v"])
        return _toml.dumps(base)

    @property
    def name(self):
        """The file path, or "<dict>"."""
        return decode(lib.hb_scene_name(self._handle.ptr))

    @property
    def sha256(self):
        """SHA-256 (hex) of the scene file's bytes (of the TOML text for a dict)."""
        return decode(lib.hb_scene_sha256(self._handle.ptr))

    @property
    def overrides(self):
        """The overrides applied with set, in order, as "key=value"."""
        return list(self._overrides)

    @property
    def path(self):
        """The scene file, or None for a scene made from a dict."""
        return self._source[1] if self._source[0] == "path" else None

    def __repr__(self):
        extra = f", {len(self._overrides)} overrides" if self._overrides else ""
        return f"<hyperbubble.Scene {self.name}{extra}>"
