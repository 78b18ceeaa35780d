// Unit-expression parser and quantity reader/formatter behind quantity.hpp (SI inside).
#include "core/quantity.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string_view>
#include <system_error>
#include <vector>

#include "core/constants.hpp"
#include "core/did_you_mean.hpp"

namespace aspi::core {
namespace {

struct Symbol {
  const char* name;
  double factor;  // SI value of one unit
  Dimension dimension;
};

// US customary factors are the exact international definitions (ft = 0.3048 m,
// lbf = 0.45359237 kg * 9.80665 m/s^2).
constexpr double kFoot = 0.3048;                 // [m]
constexpr double kInch = 0.0254;                 // [m]
constexpr double kPoundForce = 4.4482216152605;  // [N]
constexpr double kKip = 1000.0 * kPoundForce;    // [N]

// Units that take a prefix (n, u, µ, m, c, k, M, G).
const std::array<Symbol, 7> kPrefixable{{
    {"m", 1.0, dim::length},
    {"g", 1e-3, dim::mass},
    {"s", 1.0, dim::time},
    {"N", 1.0, dim::force},
    {"Pa", 1.0, dim::pressure},
    {"K", 1.0, dim::temperature},
    {"rad", 1.0, dim::angle},
}};

// Units without prefixes; looked up before prefix splitting, so "min" is a minute.
const std::array<Symbol, 13> kFixed{{
    {"deg", pi / 180.0, dim::angle},
    {"degC", 1.0, dim::temperature},
    {"min", 60.0, dim::time},
    {"h", 3600.0, dim::time},
    {"kip", kKip, dim::force},
    {"kips", kKip, dim::force},
    {"ksf", kKip / (kFoot * kFoot), dim::pressure},
    {"ft", kFoot, dim::length},
    {"in", kInch, dim::length},
    {"lbf", kPoundForce, dim::force},
    {"psi", kPoundForce / (kInch * kInch), dim::pressure},
    {"bar", 1e5, dim::pressure},
    {"atm", 101325.0, dim::pressure},
}};

struct Prefix {
  const char* text;  // UTF-8
  double factor;
};

const std::array<Prefix, 9> kPrefixes{{
    {"n", 1e-9},
    {"u", 1e-6},
    {"\xC2\xB5", 1e-6},  // µ MICRO SIGN
    {"\xCE\xBC", 1e-6},  // μ GREEK SMALL LETTER MU
    {"m", 1e-3},
    {"c", 1e-2},
    {"k", 1e3},
    {"M", 1e6},
    {"G", 1e9},
}};

std::string trim(const std::string& text) {
  const char* ws = " \t\r\n";
  const std::size_t first = text.find_first_not_of(ws);
  if (first == std::string::npos) {
    return "";
  }
  const std::size_t last = text.find_last_not_of(ws);
  return text.substr(first, last - first + 1);
}

double integer_power(double base, int n) {
  double result = 1.0;
  for (int i = 0; i < std::abs(n); ++i) {
    result *= base;
  }
  return n < 0 ? 1.0 / result : result;
}

Unit multiply(const Unit& a, const Unit& b) {
  return Unit{a.factor * b.factor, 0.0, a.dimension * b.dimension};
}
Unit divide(const Unit& a, const Unit& b) {
  return Unit{a.factor / b.factor, 0.0, a.dimension / b.dimension};
}
Unit power(const Unit& a, int n) {
  return Unit{integer_power(a.factor, n), 0.0, pow(a.dimension, n)};
}

std::vector<std::string> all_symbols() {
  std::vector<std::string> names;
  names.reserve(kFixed.size() + kPrefixable.size() * (1 + kPrefixes.size()));
  for (const Symbol& s : kFixed) {
    names.emplace_back(s.name);
  }
  for (const Symbol& s : kPrefixable) {
    names.emplace_back(s.name);
  }
  for (const Prefix& p : kPrefixes) {
    for (const Symbol& s : kPrefixable) {
      names.push_back(std::string(p.text) + s.name);
    }
  }
  return names;
}

bool lookup_symbol(const std::string& name, Unit& out) {
  for (const Symbol& s : kFixed) {
    if (name == s.name) {
      out = Unit{s.factor, 0.0, s.dimension};
      return true;
    }
  }
  for (const Symbol& s : kPrefixable) {
    if (name == s.name) {
      out = Unit{s.factor, 0.0, s.dimension};
      return true;
    }
  }
  for (const Prefix& p : kPrefixes) {
    const std::string_view prefix(p.text);
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) {
      continue;
    }
    const std::string rest = name.substr(prefix.size());
    for (const Symbol& s : kPrefixable) {
      if (rest == s.name) {
        out = Unit{p.factor * s.factor, 0.0, s.dimension};
        return true;
      }
    }
  }
  return false;
}

// Recursive-descent parser for the grammar documented at parse_unit().
class UnitParser {
 public:
  explicit UnitParser(const std::string& text) : text_(text) {}

  Unit parse() {
    skip_space();
    if (at_end()) {
      return Unit{};
    }
    Unit unit = parse_quotient();
    skip_space();
    if (!at_end()) {
      fail("unexpected '" + text_.substr(pos_, 1) + "'");
    }
    return unit;
  }

 private:
  Unit parse_quotient() {
    Unit unit = parse_product();
    for (;;) {
      skip_space();
      if (peek() != '/') {
        return unit;
      }
      ++pos_;
      unit = divide(unit, parse_product());
    }
  }

  Unit parse_product() {
    Unit unit = parse_power();
    for (;;) {
      const std::size_t before = pos_;
      skip_space();
      const char c = peek();
      if (c == '*' || c == '.') {
        ++pos_;
        unit = multiply(unit, parse_power());
      } else if (pos_ > before && starts_primary()) {
        unit = multiply(unit, parse_power());  // a space is a product: "kN m"
      } else {
        return unit;
      }
    }
  }

  Unit parse_power() {
    const std::size_t start = pos_;
    Unit unit = parse_primary();
    if (std::isdigit(static_cast<unsigned char>(peek()))) {
      fail("write powers with '^', e.g. '" + text_.substr(start, pos_ - start) + "^" +
           text_.substr(pos_, 1) + "'");
    }
    const std::size_t before_space = pos_;
    skip_space();
    if (peek() == '^') {
      ++pos_;
      skip_space();
      return power(unit, parse_exponent());
    }
    pos_ = before_space;  // the space may be an implicit product, seen by parse_product()
    if (match("\xC2\xB2")) {
      return power(unit, 2);  // ²
    }
    if (match("\xC2\xB3")) {
      return power(unit, 3);  // ³
    }
    return unit;
  }

  int parse_exponent() {
    const bool parenthesised = peek() == '(';
    if (parenthesised) {
      ++pos_;
    }
    int sign = 1;
    if (peek() == '+' || peek() == '-') {
      sign = peek() == '-' ? -1 : 1;
      ++pos_;
    }
    const std::size_t start = pos_;
    while (std::isdigit(static_cast<unsigned char>(peek()))) {
      ++pos_;
    }
    if (pos_ == start) {
      fail("expected an integer exponent after '^'");
    }
    if (pos_ - start > 3) {
      fail("exponent too large");
    }
    const int value = std::stoi(text_.substr(start, pos_ - start));
    if (parenthesised) {
      if (peek() != ')') {
        fail("expected ')' after the exponent");
      }
      ++pos_;
    }
    return sign * value;
  }

  Unit parse_primary() {
    skip_space();
    const char c = peek();
    if (c == '(') {
      ++pos_;
      skip_space();
      Unit unit = parse_quotient();
      skip_space();
      if (peek() != ')') {
        fail("expected ')'");
      }
      ++pos_;
      return unit;
    }
    if (c == '1') {
      ++pos_;
      if (std::isdigit(static_cast<unsigned char>(peek())) || peek() == '.') {
        fail("only the number 1 may appear in a unit (as in '1/K')");
      }
      return Unit{};
    }
    if (!starts_symbol()) {
      if (at_end()) {
        fail("unit ends unexpectedly");
      }
      if (static_cast<unsigned char>(peek()) >= 0x80)
        fail("unexpected " + non_ascii_here() + " (write units in ASCII letters)");
      fail("unexpected '" + text_.substr(pos_, 1) + "'");
    }
    const std::size_t start = pos_;
    // A symbol may start with a micro sign (two UTF-8 bytes); letters follow.
    if (!match("\xC2\xB5")) {
      match("\xCE\xBC");
    }
    while (std::isalpha(static_cast<unsigned char>(peek()))) {
      ++pos_;
    }
    const std::string name = text_.substr(start, pos_ - start);
    Unit unit;
    if (!lookup_symbol(name, unit)) {
      // "kPа" with a Cyrillic а: name the character instead of suggesting "kip" for "kP".
      if (static_cast<unsigned char>(peek()) >= 0x80)
        fail("'" + name + "' is followed by " + non_ascii_here() +
             ", not a Latin letter (a look-alike from another alphabet?); write units in ASCII");
      const std::string suggestion = closest_match(name, all_symbols());
      throw QuantityError("unknown unit '" + name + "'" +
                          (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)"));
    }
    return unit;
  }

  /// The UTF-8 character at pos_ as "'a' (U+0430)", or its byte when it is not valid UTF-8.
  std::string non_ascii_here() const {
    const auto lead = static_cast<unsigned char>(peek());
    const int length = lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC0 ? 2 : 1;
    unsigned long code = length == 1 ? lead : lead & (0x7F >> length);
    for (int k = 1; k < length; ++k) {
      const auto c = static_cast<unsigned char>(pos_ + k < text_.size() ? text_[pos_ + k] : 0);
      if ((c & 0xC0) != 0x80) return "the byte 0x" + hex(lead) + " (not UTF-8)";
      code = (code << 6) | (c & 0x3F);
    }
    if (length == 1) return "the byte 0x" + hex(lead) + " (not UTF-8)";
    char u[16];
    std::snprintf(u, sizeof u, "U+%04lX", code);
    return "the non-ASCII character '" + text_.substr(pos_, length) + "' (" + u + ")";
  }
  static std::string hex(unsigned value) {
    char b[8];
    std::snprintf(b, sizeof b, "%02X", value);
    return b;
  }

  bool starts_symbol() const {
    return std::isalpha(static_cast<unsigned char>(peek())) ||
           text_.compare(pos_, 2, "\xC2\xB5") == 0 || text_.compare(pos_, 2, "\xCE\xBC") == 0;
  }
  bool starts_primary() const { return starts_symbol() || peek() == '1' || peek() == '('; }

  bool match(const char* literal) {
    const std::string_view lit(literal);
    if (text_.compare(pos_, lit.size(), lit) != 0) {
      return false;
    }
    pos_ += lit.size();
    return true;
  }
  char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
  bool at_end() const { return pos_ >= text_.size(); }
  void skip_space() {
    while (peek() == ' ' || peek() == '\t') {
      ++pos_;
    }
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw QuantityError("bad unit '" + text_ + "': " + what);
  }

  const std::string& text_;
  std::size_t pos_ = 0;
};

// "a pressure (Pa)", "an angle (rad)", "a unit weight ...".
std::string with_article(const Dimension& d) {
  if (d == dim::dimensionless) {
    return "a plain number (dimensionless)";
  }
  const std::string name = d.to_string();
  const bool vowel = name.find_first_of("aeiou") == 0 && name.rfind("unit", 0) != 0;
  return (vowel ? "an " : "a ") + name;
}

std::string expected_phrase(const Dimension& d) {
  if (d == dim::dimensionless) {
    return "expected a plain number, e.g. \"0.3\"";
  }
  return "expected " + with_article(d) + ", e.g. \"" + d.example() + "\"";
}

}  // namespace

Unit parse_unit(const std::string& unit) {
  const std::string text = trim(unit);
  Unit parsed = UnitParser(text).parse();
  if (text == "degC") {
    parsed.offset = 273.15;  // only a lone degC is an absolute Celsius scale
  }
  return parsed;
}

QuantityText split_quantity(const std::string& text) {
  const std::string t = trim(text);
  const char* first = t.data();
  const char* last = t.data() + t.size();
  // from_chars takes no leading '+'; skip one, but not "+-3".
  if (first != last && *first == '+' && first + 1 != last && first[1] != '-') {
    ++first;
  }
  double number = 0.0;
  const auto [end, error] = std::from_chars(first, last, number, std::chars_format::general);
  if (error == std::errc::result_out_of_range) {
    throw QuantityError("number out of range in \"" + t + "\"");
  }
  if (error != std::errc() || !std::isfinite(number)) {
    throw QuantityError("\"" + t + "\" does not start with a number");
  }
  return QuantityText{number, trim(std::string(end, last))};
}

double parse_quantity(const std::string& text, const Dimension& expected) {
  const std::string t = trim(text);
  if (t.empty()) {
    throw QuantityError(expected_phrase(expected) + "; got an empty value");
  }
  QuantityText q;
  try {
    q = split_quantity(t);
  } catch (const QuantityError&) {
    throw QuantityError(expected_phrase(expected) + "; got \"" + t +
                        "\", which does not start with a finite number");
  }
  if (q.unit.empty()) {
    if (expected == dim::dimensionless) {
      return q.number;
    }
    throw QuantityError(expected_phrase(expected) + "; got bare number \"" + t + "\"");
  }
  Unit unit;
  try {
    unit = parse_unit(q.unit);
  } catch (const QuantityError& e) {
    throw QuantityError(std::string(e.what()) + " in \"" + t + "\"; " + expected_phrase(expected));
  }
  if (unit.dimension != expected) {
    throw QuantityError(expected_phrase(expected) + "; got \"" + t + "\", which is " +
                        with_article(unit.dimension));
  }
  double value = q.number * unit.factor;
  if (expected == dim::temperature && !expected.is_difference) {
    value += unit.offset;
    if (value < 0.0) {
      throw QuantityError("temperature \"" + t + "\" is below absolute zero; " +
                          expected_phrase(expected));
    }
  }
  if (!std::isfinite(value)) {
    throw QuantityError("\"" + t + "\" is out of range in SI units; " + expected_phrase(expected));
  }
  return value;
}

double in_unit(double si_value, const std::string& unit) {
  const Unit parsed = parse_unit(unit);
  return (si_value - parsed.offset) / parsed.factor;
}

std::string format_number(double value, int significant_digits) {
  if (value == 0.0) {
    value = 0.0;  // no "-0"
  }
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                    std::chars_format::general, significant_digits);
  return std::string(buffer.data(), result.ptr);
}

std::string format_quantity(double si_value, const std::string& unit, int significant_digits) {
  const std::string number = format_number(in_unit(si_value, unit), significant_digits);
  const std::string u = trim(unit);
  return u.empty() ? number : number + " " + u;
}

}  // namespace aspi::core
