// Flat JSON object of numbers (see flat_json.h).
#include "baxter_pivoting/sim/flat_json.h"
#include "baxter_pivoting/util/format.h"

#include <cctype>
#include <cmath>
#include <cstdlib>

namespace baxter_pivoting {
namespace {

struct Cursor {
  const std::string& s;
  std::size_t i = 0;
  void skipSpace() {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  }
  bool eat(char c) {
    skipSpace();
    if (i < s.size() && s[i] == c) {
      ++i;
      return true;
    }
    return false;
  }
};

bool parseKey(Cursor& c, std::string* key, std::string* error) {
  if (!c.eat('"')) {
    *error = "expected a quoted key at offset " + formatNumber(c.i);
    return false;
  }
  key->clear();
  while (c.i < c.s.size() && c.s[c.i] != '"') {
    if (c.s[c.i] == '\\') {
      if (++c.i >= c.s.size()) break;
    }
    key->push_back(c.s[c.i++]);
  }
  if (c.i >= c.s.size()) {
    *error = "unterminated key";
    return false;
  }
  ++c.i;  // closing quote
  return true;
}

}  // namespace

bool parseFlatJsonNumbers(const std::string& text, std::map<std::string, double>* values, std::string* error) {
  values->clear();
  Cursor c{text};
  c.skipSpace();
  if (c.i == text.size()) return true;  // Baxter sends "" for commands without arguments
  if (!c.eat('{')) {
    *error = "not a JSON object";
    return false;
  }
  if (!c.eat('}')) {
    for (;;) {
      std::string key;
      if (!parseKey(c, &key, error)) return false;
      if (!c.eat(':')) {
        *error = "expected ':' after \"" + key + "\"";
        return false;
      }
      c.skipSpace();
      const char* begin = text.c_str() + c.i;
      char* end = nullptr;
      const double v = std::strtod(begin, &end);
      // strtod also accepts "nan", "inf" and hex; JSON numbers start with '-' or a digit.
      if (end == begin || !(begin[0] == '-' || std::isdigit(static_cast<unsigned char>(begin[0]))) ||
          !std::isfinite(v)) {
        *error = "value of \"" + key + "\" is not a finite number";
        return false;
      }
      c.i += static_cast<std::size_t>(end - begin);
      (*values)[key] = v;
      if (c.eat(',')) continue;
      if (c.eat('}')) break;
      *error = "expected ',' or '}' after the value of \"" + key + "\"";
      return false;
    }
  }
  c.skipSpace();
  if (c.i != text.size()) {
    *error = "trailing text after the JSON object";
    return false;
  }
  return true;
}

}  // namespace baxter_pivoting
