"""Worker for test_spec_fuzz: runs load_spec (mode "load") or the whole derivation (mode
"pipeline") on spec files named on stdin, one per line, and answers one JSON line per file.

It runs in a child process so that the parent can kill it when a case hangs in C code (a huge
integer power, say), which no signal inside the process could interrupt.
"""

from __future__ import annotations

import json
import sys
import traceback


def run(mode: str, path: str) -> dict:
    from derive.spec import SpecError, load_spec
    try:
        spec = load_spec(path)
    except SpecError as exc:
        return {"kind": "spec_error", "message": str(exc)}
    except BaseException as exc:  # noqa: BLE001 - anything else is what the test hunts for
        return {"kind": "crash", "message": f"{type(exc).__name__}: {exc}"[:2000],
                "traceback": traceback.format_exc()[-4000:]}
    if mode == "load":
        return {"kind": "model", "message": spec.name}
    try:
        from derive.elastic import derive_elastic
        from derive.mechanics import derive_mechanics
        from derive.verify import verify
        mech = derive_mechanics(spec)
        term = derive_elastic(spec, mech)
        rep = verify(spec, mech, term)
        failed = [c.name for c in rep.checks if not c.passed]
        return {"kind": "report", "message": f"{spec.name}: {len(rep.checks) - len(failed)}/"
                                             f"{len(rep.checks)} passed; failed: {failed}"}
    except SpecError as exc:
        return {"kind": "spec_error", "message": str(exc)}
    except BaseException as exc:  # noqa: BLE001
        return {"kind": "crash", "message": f"{type(exc).__name__}: {exc}"[:2000],
                "traceback": traceback.format_exc()[-4000:]}


def main() -> int:
    mode = sys.argv[1]
    for line in sys.stdin:
        path = line.rstrip("\n")
        if not path:
            continue
        out = run(mode, path)
        out["path"] = path
        sys.stdout.write(json.dumps(out) + "\n")
        sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
