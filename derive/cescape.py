"""The only way derive/ writes a user's string (from a spec or a scene) into C or JSON.

    c_comment_text(s)    text safe inside a /* ... */ comment, on one line
    c_string_literal(s)  a C string literal whose value is the UTF-8 bytes of s
    json_string(s)       a JSON string (ASCII only)

What a hostile string could do in C, and what stops it:
  - end the comment (`*/`) or nest one (`/*`, an error under -Werror=comment): a backslash
    goes between the two characters;
  - a trigraph (`??/` is a backslash under -std=c11, `??/` + newline splices lines, `??'` ...):
    a backslash goes between the two question marks (`?\\?`, a valid escape in a literal);
  - a newline (then `#include ...` on a line of its own) or any control character: written
    as an escape (\\n, \\t, \\ooo), never raw; so is a backslash (\\\\), which could otherwise
    splice lines or start an escape;
  - a quote ending the literal: \\";
  - non-ASCII: UTF-8 bytes as three-digit octal escapes in literals (unlike \\x, an octal escape
    never swallows the digits that follow), \\uXXXX text in comments.
Plain printable ASCII without these sequences comes out unchanged.

In comments the escapes are text for a reader, decoded by comment_text_decode (tests use it to
check that every string round-trips).
"""

from __future__ import annotations

import json

_C_SIMPLE = {"\n": "\\n", "\t": "\\t", "\r": "\\r", "\\": "\\\\", '"': '\\"'}


def c_comment_text(s: str) -> str:
    out: list[str] = []
    for ch in str(s):
        o = ord(ch)
        prev = out[-1][-1] if out else ""
        if ch == "\\":
            out.append("\\\\")
        elif ch == "\n":
            out.append("\\n")
        elif ch == "\t":
            out.append("\\t")
        elif ch == "\r":
            out.append("\\r")
        elif o < 32 or o == 127:
            out.append(f"\\x{o:02x}")
        elif o > 127:
            out.append(f"\\u{o:04x}" if o <= 0xFFFF else f"\\U{o:08x}")
        elif (ch == "/" and prev == "*") or (ch == "*" and prev == "/") or (ch == "?" and prev == "?"):
            out.append("\\" + ch)
        else:
            out.append(ch)
    return "".join(out)


def comment_text_decode(t: str) -> str:
    """Inverse of c_comment_text."""
    out, i = [], 0
    while i < len(t):
        ch = t[i]
        if ch != "\\":
            out.append(ch)
            i += 1
            continue
        nxt = t[i + 1]
        if nxt in "\\/*?":
            out.append(nxt)
            i += 2
        elif nxt in "ntr":
            out.append({"n": "\n", "t": "\t", "r": "\r"}[nxt])
            i += 2
        else:
            width = {"x": 2, "u": 4, "U": 8}[nxt]
            out.append(chr(int(t[i + 2:i + 2 + width], 16)))
            i += 2 + width
    return "".join(out)


def c_string_literal(s: str) -> str:
    out: list[str] = []
    for b in str(s).encode("utf-8", "surrogatepass"):
        ch = chr(b)
        if ch in _C_SIMPLE:
            out.append(_C_SIMPLE[ch])
        elif b < 32 or b >= 127:
            out.append(f"\\{b:03o}")
        elif ch == "?" and out and out[-1].endswith("?"):
            out.append("\\?")
        else:
            out.append(ch)
    return '"' + "".join(out) + '"'


def json_string(s: str) -> str:
    return json.dumps(str(s), ensure_ascii=True)
