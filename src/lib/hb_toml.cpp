// hb_toml.cpp — the only C++ in the runtime: toml++ behind a C interface (hb_toml.h).
// No exception escapes: every entry point catches everything and reports it as an error.
#include "hb_toml.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace {

// toml++ (and flatten() below) recurse once per table level, array and inline table: a
// 100 KB file of `[a.a.a...]` or `x = [[[[...` overflows the stack.  Scenes nest 3 deep.
constexpr int max_depth = 64;

// A string value or key holding U+0000 would be cut short by every C consumer.
struct nul_in_string {
  toml::source_position pos;
  std::string key;
};

// Position just past the string starting at text[i] (a quote), counting newlines in *line.
size_t skip_string(const char *text, size_t len, size_t i, int *line) {
  const char q = text[i];
  const bool multi = i + 2 < len && text[i + 1] == q && text[i + 2] == q;
  i += multi ? 3 : 1;
  while (i < len) {
    const char c = text[i];
    if (c == '\\' && q == '"') {
      if (i + 1 < len && text[i + 1] == '\n') {
        ++*line;
      }
      i += 2;
      continue;
    }
    if (c == '\n') {
      if (!multi) {
        return i; // unterminated: the parser reports it
      }
      ++*line;
    }
    if (c == q) {
      if (!multi) {
        return i + 1;
      }
      if (i + 2 < len && text[i + 1] == q && text[i + 2] == q) {
        i += 3;
        while (i < len && text[i] == q) { // """a"""" ends with the last three quotes
          i++;
        }
        return i;
      }
    }
    i++;
  }
  return i;
}

// Reject nesting deeper than max_depth before toml++ sees the text: the depth of a point is
// the components of the current [table] header, plus those of the key being defined, plus one
// per open array or inline table (and the components of the keys inside inline tables).
// Strings (basic, literal, multi-line) and comments are skipped.  Returns the 1-based line at
// which the limit is crossed, or 0.
int nesting_too_deep(const char *text, size_t len) {
  char kind[max_depth + 2]; // '[' or '{' per open bracket of a value
  int kdots[max_depth + 2]; // key components inside each open inline table
  int sp = 0, header = 0, top_key = 0, line = 1;
  bool key_mode = true; // reading a key (else a value)
  auto depth = [&]() {
    int d = header + top_key;
    for (int k = 0; k < sp; k++) {
      d += 1 + (kind[k] == '{' ? kdots[k] : 0);
    }
    return d;
  };
  for (size_t i = 0; i < len; i++) {
    const char c = text[i];
    if (c == '"' || c == '\'') {
      size_t j = skip_string(text, len, i, &line);
      if (key_mode) { // a quoted key is one component, like a bare one
        if (sp == 0 && top_key == 0) {
          top_key = 1;
        }
      }
      i = j - 1;
      continue;
    }
    if (c == '#') {
      while (i < len && text[i] != '\n') {
        i++;
      }
      i--; // the newline, if any, is handled below
      continue;
    }
    if (c == '\n') {
      line++;
      if (sp == 0) {
        key_mode = true;
        top_key = 0;
      }
      continue;
    }
    if (sp == 0 && key_mode && top_key == 0 && c == '[') { // [table] or [[array of tables]]
      int comps = 1;
      size_t j = i + 1;
      while (j < len && text[j] != ']' && text[j] != '\n') {
        if (text[j] == '"' || text[j] == '\'') {
          j = skip_string(text, len, j, &line);
          continue;
        }
        comps += text[j] == '.';
        j++;
      }
      if (comps > max_depth) {
        return line;
      }
      header = comps;
      while (j < len && text[j] == ']') {
        j++;
      }
      i = j - 1;
      continue;
    }
    if (key_mode) {
      if (c == '=') {
        key_mode = false;
        if (sp == 0 && top_key == 0) {
          top_key = 1;
        }
      } else if (c == '.') {
        if (sp == 0) {
          top_key += top_key == 0 ? 2 : 1;
        } else {
          kdots[sp - 1]++;
        }
      } else if (c == '}' && sp > 0) { // {} and a trailing key-less close
        sp--;
        key_mode = false; // back in the value that the inline table was
      } else if (sp == 0 && top_key == 0 && c != ' ' && c != '\t' && c != '\r') {
        top_key = 1;
      }
      if (depth() > max_depth) {
        return line;
      }
      continue;
    }
    if (c == '[' || c == '{') {
      if (sp > max_depth) {
        return line;
      }
      kind[sp] = c;
      kdots[sp] = 0;
      sp++;
      key_mode = c == '{';
      if (depth() > max_depth) {
        return line;
      }
    } else if ((c == ']' || c == '}') && sp > 0) {
      sp--;
    } else if (c == ',' && sp > 0 && kind[sp - 1] == '{') {
      key_mode = true;
      kdots[sp - 1] = 0;
    }
  }
  return 0;
}

char *dup_string(std::string_view s) {
  char *p = static_cast<char *>(std::malloc(s.size() + 1));
  if (p != nullptr) {
    std::memcpy(p, s.data(), s.size());
    p[s.size()] = '\0';
  }
  return p;
}

bool fill_value(const toml::node &node, hb_tv &v) {
  v.line = static_cast<int>(node.source().begin.line);
  v.column = static_cast<int>(node.source().begin.column);
  if (auto i = node.as_integer()) {
    v.type = HB_TV_INT;
    v.ival = i->get();
    v.num = static_cast<double>(i->get());
  } else if (auto f = node.as_floating_point()) {
    v.type = HB_TV_FLOAT;
    v.num = f->get();
  } else if (auto s = node.as_string()) {
    if (s->get().find('\0') != std::string::npos) {
      throw nul_in_string{node.source().begin, v.key != nullptr ? v.key : ""};
    }
    v.type = HB_TV_STRING;
    v.str = dup_string(s->get());
    if (v.str == nullptr) {
      return false;
    }
  } else if (auto b = node.as_boolean()) {
    v.type = HB_TV_BOOL;
    v.ival = b->get() ? 1 : 0;
  } else if (auto a = node.as_array()) {
    v.type = HB_TV_ARRAY;
    v.arr_ok = 1;
    v.n_arr = a->size();
    v.arr = static_cast<double *>(std::calloc(a->size() + 1, sizeof(double)));
    if (v.arr == nullptr) {
      return false;
    }
    for (size_t i = 0; i < a->size(); i++) {
      const toml::node &e = (*a)[i];
      if (auto ei = e.as_integer()) {
        v.arr[i] = static_cast<double>(ei->get());
      } else if (auto ef = e.as_floating_point()) {
        v.arr[i] = ef->get();
      } else {
        v.arr_ok = 0;
      }
    }
  } else {
    v.type = HB_TV_OTHER;
  }
  return true;
}

void flatten(const toml::table &t, const std::string &prefix, std::vector<hb_tv> &out) {
  for (auto &&[k, node] : t) {
    std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (k.str().find('\0') != std::string_view::npos) {
      throw nul_in_string{k.source().begin, key};
    }
    if (auto sub = node.as_table()) {
      if (sub->empty()) { // no leaf would name it: an entry of its own, at its header
        hb_tv v{};
        v.key = dup_string(key);
        if (v.key == nullptr) {
          throw std::bad_alloc();
        }
        v.type = HB_TV_TABLE;
        // a [header] at its '[', an inline `key = {}` at its key
        const toml::source_region &src =
            (sub->is_inline() || node.source().begin.line == 0) ? k.source() : node.source();
        v.line = static_cast<int>(src.begin.line);
        v.column = static_cast<int>(src.begin.column);
        out.push_back(v);
      }
      flatten(*sub, key, out);
      continue;
    }
    hb_tv v{};
    v.key = dup_string(key);
    try {
      if (v.key == nullptr || !fill_value(node, v)) {
        throw std::bad_alloc();
      }
    } catch (...) {
      hb_tv_clear(&v);
      throw;
    }
    if (k.source().begin.line > 0) { // point at the key, where a person looks first
      v.line = static_cast<int>(k.source().begin.line);
      v.column = static_cast<int>(k.source().begin.column);
    }
    out.push_back(v);
  }
}

} // namespace

extern "C" void hb_tv_clear(hb_tv *v) {
  if (v == nullptr) {
    return;
  }
  std::free(v->key);
  std::free(v->str);
  std::free(v->arr);
  v->key = nullptr;
  v->str = nullptr;
  v->arr = nullptr;
}

extern "C" void hb_toml_free(hb_tv *v, size_t n) {
  if (v == nullptr) {
    return;
  }
  for (size_t i = 0; i < n; i++) {
    hb_tv_clear(&v[i]);
  }
  std::free(v);
}

extern "C" int hb_toml_flatten(const char *text, size_t len, const char *name, hb_tv **out,
                               size_t *n, char *err, size_t errlen) {
  *out = nullptr;
  *n = 0;
  std::vector<hb_tv> vals;
  if (int line = nesting_too_deep(text, len)) {
    std::snprintf(err, errlen, "%s:%d: nesting deeper than %d", name, line, max_depth);
    return -1;
  }
  try {
    toml::table tbl = toml::parse(std::string_view(text, len), std::string_view(name));
    flatten(tbl, "", vals);
    hb_tv *arr = static_cast<hb_tv *>(std::calloc(vals.size() + 1, sizeof(hb_tv)));
    if (arr == nullptr) {
      throw std::bad_alloc();
    }
    for (size_t i = 0; i < vals.size(); i++) {
      arr[i] = vals[i];
    }
    *out = arr;
    *n = vals.size();
    return 0;
  } catch (const nul_in_string &e) {
    std::snprintf(err, errlen, "%s:%u:%u: key '%s': a string must not contain U+0000 (NUL)", name,
                  static_cast<unsigned>(e.pos.line), static_cast<unsigned>(e.pos.column),
                  e.key.c_str());
  } catch (const toml::parse_error &e) {
    std::snprintf(err, errlen, "%s:%u:%u: TOML syntax error: %.*s", name,
                  static_cast<unsigned>(e.source().begin.line),
                  static_cast<unsigned>(e.source().begin.column),
                  static_cast<int>(e.description().size()), e.description().data());
  } catch (const std::bad_alloc &) {
    std::snprintf(err, errlen, "%s: out of memory while parsing", name);
  } catch (...) {
    std::snprintf(err, errlen, "%s: unexpected error while parsing", name);
  }
  for (auto &v : vals) {
    hb_tv_clear(&v);
  }
  return -1;
}

extern "C" int hb_toml_parse_value(const char *text, hb_tv *out, char *err, size_t errlen) {
  *out = hb_tv{};
  try {
    std::string doc = std::string("v = ") + text + "\n";
    if (nesting_too_deep(doc.data(), doc.size()) != 0) {
      std::snprintf(err, errlen, "nesting deeper than %d", max_depth);
      return -1;
    }
    toml::table tbl = toml::parse(doc, std::string_view("--set"));
    const toml::node *node = tbl.get("v");
    if (node == nullptr || node->is_table()) {
      std::snprintf(err, errlen, "not a single value: %s", text);
      return -1;
    }
    if (!fill_value(*node, *out)) {
      hb_tv_clear(out);
      throw std::bad_alloc();
    }
    out->line = 0;
    out->column = 0;
    return 0;
  } catch (const nul_in_string &) {
    hb_tv_clear(out);
    std::snprintf(err, errlen, "a string must not contain U+0000 (NUL)");
  } catch (const toml::parse_error &e) {
    std::snprintf(err, errlen, "%.*s", static_cast<int>(e.description().size()),
                  e.description().data());
  } catch (...) {
    std::snprintf(err, errlen, "cannot parse value: %s", text);
  }
  return -1;
}
