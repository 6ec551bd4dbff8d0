/*
 * hb_json.h — the one writer of JSON strings on the C side.
 *
 * Every string that reaches a JSON document (summaries, `models --json`, the resolved scene
 * that `compile` hands to derive/scene_rhs.py, a compiled solver's summary) goes through
 * hb_json_write_string, so that a scene path, a --set value or a model name can never end
 * the string early or smuggle in raw control characters.  Part of libhyperbubble; installed
 * with the headers of the generated C (the compiled solvers call it).
 */
#ifndef HB_JSON_H
#define HB_JSON_H

#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Write s (NUL-terminated) to fp as a JSON string, quotes included: '"' and '\' escaped,
 * every control character (< 0x20) and DEL as \u00XX, each byte that is not part of a valid
 * UTF-8 sequence (overlong forms, surrogates and code points above U+10FFFF included) as
 * \ufffd.  A NULL s is written as "".  Returns 0, or -1 when a write failed. */
int hb_json_write_string(FILE *fp, const char *s);

#ifdef __cplusplus
}
#endif

#endif /* HB_JSON_H */
