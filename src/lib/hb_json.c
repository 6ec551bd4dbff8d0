/* hb_json.c — JSON string escaping (hb_json.h). */
#include "hb_json.h"

#include <stddef.h>

/* Length of the valid UTF-8 sequence at p (1..4), or 0 if the bytes there are not one
 * (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF). */
static size_t utf8_seq(const unsigned char *p) {
  unsigned char c = p[0];
  if (c < 0x80) {
    return 1;
  }
  size_t n;
  unsigned char lo = 0x80, hi = 0xBF; /* the range of the second byte */
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    lo = c == 0xE0 ? 0xA0 : 0x80;
    hi = c == 0xED ? 0x9F : 0xBF;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    lo = c == 0xF0 ? 0x90 : 0x80;
    hi = c == 0xF4 ? 0x8F : 0xBF;
  } else {
    return 0;
  }
  if (p[1] < lo || p[1] > hi) {
    return 0;
  }
  for (size_t i = 2; i < n; i++) { /* a NUL stops here too: it is not a continuation byte */
    if (p[i] < 0x80 || p[i] > 0xBF) {
      return 0;
    }
  }
  return n;
}

int hb_json_write_string(FILE *fp, const char *s) {
  const unsigned char *p = (const unsigned char *)(s != NULL ? s : "");
  int bad = putc('"', fp) == EOF;
  while (*p != '\0' && !bad) {
    unsigned char c = *p;
    if (c == '"' || c == '\\') {
      bad = putc('\\', fp) == EOF || putc(c, fp) == EOF;
      p++;
    } else if (c < 0x20 || c == 0x7F) {
      bad = fprintf(fp, "\\u%04x", (unsigned)c) < 0;
      p++;
    } else {
      size_t n = utf8_seq(p);
      if (n == 0) {
        bad = fputs("\\ufffd", fp) == EOF;
        p++;
      } else {
        bad = fwrite(p, 1, n, fp) != n;
        p += n;
      }
    }
  }
  if (!bad) {
    bad = putc('"', fp) == EOF;
  }
  return bad ? -1 : 0;
}
