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
    if (v.key == nullptr || !fill_value(node, v)) {
      hb_tv_clear(&v);
      throw std::bad_alloc();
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
  } catch (const toml::parse_error &e) {
    std::snprintf(err, errlen, "%.*s", static_cast<int>(e.description().size()),
                  e.description().data());
  } catch (...) {
    std::snprintf(err, errlen, "cannot parse value: %s", text);
  }
  return -1;
}
