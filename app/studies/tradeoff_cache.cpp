#include "app/studies/tradeoff_cache.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace saw {
namespace {

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (unsigned char ch : s) {
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += static_cast<char>(ch);
    } else if (ch < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", ch);
      out += buf;
    } else {
      out += static_cast<char>(ch);
    }
  }
  return out + "\"";
}

struct Parser {
  const std::string& t;
  std::size_t i = 0;
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error("offset " + std::to_string(i) + ": " + why);
  }
  void ws() {
    while (i < t.size() && (t[i] == ' ' || t[i] == '\n' || t[i] == '\r' || t[i] == '\t')) ++i;
  }
  bool eat(char c) {
    ws();
    if (i < t.size() && t[i] == c) {
      ++i;
      return true;
    }
    return false;
  }
  std::string string() {
    if (!eat('"')) fail("expected a string");
    std::string s;
    while (i < t.size() && t[i] != '"') {
      char c = t[i++];
      if (c == '\\') {
        if (i >= t.size()) fail("unterminated escape");
        const char e = t[i++];
        switch (e) {
          case 'n': s += '\n'; break;
          case 't': s += '\t'; break;
          case 'r': s += '\r'; break;
          case 'b': s += '\b'; break;
          case 'f': s += '\f'; break;
          case 'u': {
            if (i + 4 > t.size()) fail("short \\u escape");
            const long cp = std::strtol(t.substr(i, 4).c_str(), nullptr, 16);
            i += 4;
            if (cp >= 0x80) fail("only \\u00XX escapes are supported");
            s += static_cast<char>(cp);
            break;
          }
          default: s += e;
        }
      } else {
        s += c;
      }
    }
    if (i >= t.size()) fail("unterminated string");
    ++i;
    return s;
  }
};

}  // namespace

void FlatJson::remember(const std::string& key) {
  if (numbers_.count(key) == 0 && strings_.count(key) == 0) order_.push_back(key);
}

void FlatJson::set(const std::string& key, double value) {
  remember(key);
  strings_.erase(key);
  numbers_[key] = value;
}

void FlatJson::set(const std::string& key, const std::string& value) {
  remember(key);
  numbers_.erase(key);
  strings_[key] = value;
}

bool FlatJson::has(const std::string& key) const { return numbers_.count(key) || strings_.count(key); }

double FlatJson::num(const std::string& key, double fallback) const {
  auto it = numbers_.find(key);
  return it == numbers_.end() || std::isnan(it->second) ? fallback : it->second;
}

std::string FlatJson::str(const std::string& key, const std::string& fallback) const {
  auto it = strings_.find(key);
  return it == strings_.end() ? fallback : it->second;
}

std::string FlatJson::dump() const {
  std::string out = "{\n";
  for (std::size_t k = 0; k < order_.size(); ++k) {
    const std::string& key = order_[k];
    out += "  " + quote(key) + ": ";
    if (auto s = strings_.find(key); s != strings_.end()) {
      out += quote(s->second);
    } else {
      const double v = numbers_.at(key);
      if (std::isfinite(v)) {
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.17g", v);
        out += buf;
      } else {
        out += "null";
      }
    }
    out += k + 1 < order_.size() ? ",\n" : "\n";
  }
  return out + "}\n";
}

FlatJson FlatJson::parse(const std::string& text) {
  FlatJson j;
  Parser p{text};
  if (!p.eat('{')) p.fail("expected '{'");
  if (p.eat('}')) return j;
  do {
    p.ws();
    const std::string key = p.string();
    if (!p.eat(':')) p.fail("expected ':' after \"" + key + "\"");
    p.ws();
    if (p.i < text.size() && text[p.i] == '"') {
      j.set(key, p.string());
    } else if (text.compare(p.i, 4, "null") == 0) {
      p.i += 4;
      j.set(key, std::numeric_limits<double>::quiet_NaN());
    } else if (text.compare(p.i, 4, "true") == 0) {
      p.i += 4;
      j.set(key, 1.0);
    } else if (text.compare(p.i, 5, "false") == 0) {
      p.i += 5;
      j.set(key, 0.0);
    } else {
      const char* start = text.c_str() + p.i;
      char* end = nullptr;
      const double v = std::strtod(start, &end);
      if (end == start) p.fail("expected a number, string or null for \"" + key + "\"");
      p.i += static_cast<std::size_t>(end - start);
      j.set(key, v);
    }
  } while (p.eat(','));
  if (!p.eat('}')) p.fail("expected ',' or '}'");
  return j;
}

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace saw
