"""The CSVs of `hyperbubble sweep -o` and `hyperbubble run -o/--events` read by common tools
without special options (ctest sweep.csv_pandas and sweep.csv_matlab).

  check_csv.py pandas  SWEEP.csv SERIES.csv FAILED_SERIES.csv EVENTS.csv
      pandas.read_csv with default options: column names, dtypes, NaN for empty measures,
      row counts, status and message columns (the sweep is the one sweep_test.sh `csv_*` runs).
  check_csv.py matlab  FILE:TEXTCOLS ...
      the rules MATLAB's readtable (and Octave's csv readers) need, checked with the standard
      library only: see check_matlab_rules().  TEXTCOLS are the columns allowed to hold text
      (comma-separated, may be empty); every other column must be numeric.

Octave (7.3 in Debian bookworm: 194 packages, 493 MB) is not installed for this, and it has no
readtable; the rules below are what readtable's default import (detectImportOptions) relies on.
"""

import csv
import math
import re
import sys

SERIES_COLS = ["t_s", "R_m", "Rdot_m_per_s", "Rddot_m_per_s2", "pB_Pa", "pinf_Pa", "E_Pa"]
SWEEP_COLS = ["index", "solve.max_steps", "medium.model", "forcing.frequency", "amplitude",
              "R_max_over_R0", "collapse_time_s", "f_peak_Hz", "steps", "status", "message"]
SWEEP_MEASURES = ["amplitude", "R_max_over_R0", "collapse_time_s", "f_peak_Hz", "steps"]
# the sweep of sweep_test.sh csv_*: max_steps x model x frequency, the last fastest
SWEEP_POINTS = [(s, m, f) for s in (20, 1000000) for m in ("neo_hookean", "no_such_model")
                for f in (1e5, 3e5)]

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
    return cond


# ------------------------------------------------------------------ MATLAB readtable rules

# A number as MATLAB's text-to-double conversion reads it (what %.17g prints for finite values).
NUMBER = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$")
IDENT = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")


def make_valid_name(name):
    """matlab.lang.makeValidName as readtable applies it (VariableNamingRule 'modify')."""
    s = re.sub(r"[^A-Za-z0-9_]", "_", name)
    if not re.match(r"^[A-Za-z]", s):
        s = "x" + s
    return s[:63]


def split_rfc4180(text):
    """Split into records of fields, strictly by RFC 4180 (LF or CRLF line ends).  Returns
    (records, quoted) where quoted[i][j] says whether field j of record i was quoted; raises
    ValueError on a quote inside an unquoted field or text after a closing quote."""
    records, quoted, fields, fq = [], [], [], []
    i, n = 0, len(text)
    while i < n:
        if text[i] == '"':
            j, buf = i + 1, []
            while True:
                k = text.find('"', j)
                if k < 0:
                    raise ValueError("unterminated quoted field at offset %d" % i)
                buf.append(text[j:k])
                if k + 1 < n and text[k + 1] == '"':
                    buf.append('"')
                    j = k + 2
                    continue
                i = k + 1
                break
            fields.append("".join(buf))
            fq.append(True)
        else:
            m = re.compile(r"[^,\r\n]*").match(text, i)
            if '"' in m.group(0):
                raise ValueError("a quote inside an unquoted field: %r" % m.group(0))
            fields.append(m.group(0))
            fq.append(False)
            i = m.end()
        if i < n and text[i] == ",":
            i += 1  # a comma before a line end starts an empty last field (matched next)
            continue
        if text.startswith("\r\n", i):
            i += 2
        elif i < n and text[i] == "\n":
            i += 1
        elif i < n:
            raise ValueError("text after a closing quote at offset %d" % i)
        records.append(fields)
        quoted.append(fq)
        fields, fq = [], []
    if fields:
        records.append(fields)
        quoted.append(fq)
    return records, quoted


def check_matlab_rules(path, text_cols):
    raw = open(path, "rb").read()
    where = path
    nfail = len(failures)
    check(not raw.startswith(b"\xef\xbb\xbf"), "%s: a byte-order mark" % where)
    try:
        text = raw.decode("ascii")
    except UnicodeDecodeError:
        text = raw.decode("utf-8")  # readtable reads UTF-8; the header must still be ASCII
    check(raw.endswith(b"\n"), "%s: the last line has no line end" % where)
    check(b"\r" not in raw, "%s: CR in the file (LF line ends expected)" % where)
    lines = text.split("\n")[:-1] if text.endswith("\n") else text.split("\n")
    check(all(ln != "" for ln in lines), "%s: a blank line" % where)
    check(not any(ln.startswith(("#", "%")) for ln in lines), "%s: a comment line" % where)
    check(not any(ln.endswith(",") for ln in lines), "%s: a trailing comma" % where)
    try:
        records, quoted = split_rfc4180(text)
    except ValueError as e:
        check(False, "%s: not RFC 4180: %s" % (where, e))
        return
    header = records[0]
    check(not any(quoted[0]), "%s: a quoted header field" % where)
    check(all(re.match(r"^[\x21-\x7e]+$", h) for h in header),
          "%s: a header name that is empty or not printable ASCII: %r" % (where, header))
    # one header row: no header name is a number
    check(not any(NUMBER.match(h) for h in header), "%s: a numeric header name" % where)
    valid = [make_valid_name(h) for h in header]
    check(len(set(header)) == len(header), "%s: duplicate column names" % where)
    check(len(set(valid)) == len(valid),
          "%s: column names collide after readtable's renaming: %s" % (where, valid))
    for h, v in zip(header, valid):
        # identifiers are kept; the dotted sweep keys are renamed (docs/design.md says so)
        check(IDENT.match(h) or "." in h, "%s: column %r is renamed to %r (not documented)" % (where, h, v))
    for k, rec in enumerate(records[1:], start=2):
        check(len(rec) == len(header), "%s:%d: %d fields, header has %d" % (where, k, len(rec), len(header)))
    for c, h in enumerate(header):
        col = [rec[c] for rec in records[1:] if c < len(rec)]
        if h in text_cols:
            continue
        bad = [v for v in col if v != "" and not NUMBER.match(v)]
        check(not bad, "%s: numeric column %r holds %r (not a number readtable reads)" % (where, h, bad[:3]))
        nums = [float(v) for v in col if NUMBER.match(v)]
        check(all(math.isfinite(x) for x in nums), "%s: %r is not finite" % (where, h))
    for c, h in enumerate(header):
        if h == "message":  # documented: always quoted
            check(all(q[c] for q in quoted[1:] if c < len(q)), "%s: an unquoted message" % where)
    if len(failures) > nfail:
        return
    print("%s: %d rows x %d columns meet readtable's rules (text columns %s; renamed: %s)"
          % (where, len(records) - 1, len(header), sorted(text_cols) or "none",
             ", ".join("%s -> %s" % (h, v) for h, v in zip(header, valid) if h != v) or "none"))


# ------------------------------------------------------------------ pandas


def raw_rows(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))


def same_number(a, text):
    """pandas' default float parser is not always correctly rounded: allow 1 ulp."""
    b = float(text)
    return a == b or abs(a - b) <= 2.0 * abs(b) * sys.float_info.epsilon


def is_number_dtype(pd, col):
    return pd.api.types.is_numeric_dtype(col) and not pd.api.types.is_bool_dtype(col)


def check_pandas_sweep(pd, path):
    df = pd.read_csv(path)
    raw = raw_rows(path)
    check(list(df.columns) == SWEEP_COLS, "sweep columns %s" % list(df.columns))
    check(len(df) == len(SWEEP_POINTS) == len(raw) - 1, "sweep rows %d" % len(df))
    if failures:
        return
    dt = {c: str(df[c].dtype) for c in df.columns}
    check(dt["index"] == "int64" and dt["solve.max_steps"] == "int64", "integer dtypes %s" % dt)
    for c in ["forcing.frequency", "amplitude", "R_max_over_R0", "collapse_time_s", "f_peak_Hz", "steps"]:
        # float64: these columns have empty fields (NaN), or values written 1e5
        check(pd.api.types.is_float_dtype(df[c]), "%s: dtype %s, expected float64" % (c, dt[c]))
    for c in ["medium.model", "status", "message"]:
        check(dt[c] == "object", "%s: dtype %s, expected object (text)" % (c, dt[c]))
    for i, (steps, model, freq) in enumerate(SWEEP_POINTS):
        r = df.iloc[i]
        st = "scene_error" if model == "no_such_model" else "max_steps" if steps == 20 else "ok"
        check(r["index"] == i and r["solve.max_steps"] == steps and r["medium.model"] == model
              and r["forcing.frequency"] == freq, "row %d keys %s" % (i, list(r)[:4]))
        check(r["status"] == st, "row %d: status %r, expected %r" % (i, r["status"], st))
        if st == "ok":
            # the message is written "" for an ok point, which pandas reads as NaN (missing)
            check(pd.isna(r["message"]), "row %d: ok point with message %r" % (i, r["message"]))
            for c in SWEEP_MEASURES:
                check(math.isfinite(r[c]) and same_number(r[c], raw[i + 1][SWEEP_COLS.index(c)]),
                      "row %d: %s = %r, CSV text %r" % (i, c, r[c], raw[i + 1][SWEEP_COLS.index(c)]))
        else:
            for c in SWEEP_MEASURES:
                check(pd.isna(r[c]), "row %d (%s): %s = %r, expected NaN (empty field)" % (i, st, c, r[c]))
            check(isinstance(r["message"], str) and len(r["message"]) > 0, "row %d: no message" % i)
        if st == "scene_error":
            # a message with a comma and doubled quotes comes back whole, quotes undoubled
            m = r["message"]
            check('unknown model "no_such_model"' in m and "," in m and '""' not in m,
                  "row %d: message %r" % (i, m))
            check(m == raw[i + 1][-1], "row %d: pandas and csv read the message differently" % i)
    print("sweep %s: %d rows; dtypes %s; %d ok, %d failed with NaN measures; quoted message with a"
          " comma and quotes read whole" % (path, len(df), dt, int((df["status"] == "ok").sum()),
                                            int((df["status"] != "ok").sum())))


def check_pandas_series(pd, path, emit):
    df = pd.read_csv(path)
    raw = raw_rows(path)
    cols = SERIES_COLS + (["p_emit_Pa"] if emit else [])
    check(list(df.columns) == cols, "%s: columns %s" % (path, list(df.columns)))
    check(len(df) == len(raw) - 1 and len(df) >= 2, "%s: %d rows, %d lines" % (path, len(df), len(raw)))
    # numeric: float64, or int64 for a column whose every value prints as an integer (%.17g of
    # a constant p_inf = 1.01e7 is "10100000"): both exact, both numeric
    check(all(is_number_dtype(pd, df[c]) for c in df.columns),
          "%s: dtypes %s" % (path, dict(df.dtypes.astype(str))))
    if failures:
        return
    check(not df.isna().any().any(), "%s: NaN in the series" % path)
    check(bool(df["t_s"].is_monotonic_increasing) and df["t_s"].is_unique, "%s: t_s not increasing" % path)
    k = len(df) // 2
    check(all(same_number(df.iloc[k][c], raw[k + 1][j]) for j, c in enumerate(cols)),
          "%s: row %d differs from its text" % (path, k))
    print("series %s: %d rows x %d numeric columns (%s), no NaN, t increasing"
          % (path, len(df), len(cols), ", ".join(sorted(set(df.dtypes.astype(str))))))


def check_pandas_events(pd, path):
    df = pd.read_csv(path)
    check(list(df.columns) == ["t_s", "R_m", "kind"], "%s: columns %s" % (path, list(df.columns)))
    check(len(df) >= 2, "%s: %d events" % (path, len(df)))
    if failures:
        return
    check(is_number_dtype(pd, df["t_s"]) and is_number_dtype(pd, df["R_m"]), "%s: dtypes" % path)
    check(set(df["kind"]) <= {"min", "max"}, "%s: kinds %s" % (path, set(df["kind"])))
    print("events %s: %d rows (%s)" % (path, len(df), dict(df["kind"].value_counts())))


def main(argv):
    if argv[1] == "pandas":
        try:
            import pandas as pd
        except ImportError:
            print("%s has no pandas: skipped (apt-get install python3-pandas)" % sys.executable)
            return 77
        print("pandas %s on %s" % (pd.__version__, sys.executable))
        sweep, series, failed_series, events = argv[2:6]
        check_pandas_sweep(pd, sweep)
        check_pandas_series(pd, series, emit=True)
        check_pandas_series(pd, failed_series, emit=False)
        check_pandas_events(pd, events)
    elif argv[1] == "matlab":
        for spec in argv[2:]:
            path, _, text = spec.partition(":")
            check_matlab_rules(path, set(t for t in text.split(",") if t))
    else:
        print("usage: check_csv.py pandas|matlab ...", file=sys.stderr)
        return 2
    for f in failures:
        print("FAIL: " + f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
