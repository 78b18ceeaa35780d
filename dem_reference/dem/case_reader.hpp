// The case-file reader of aspi-dem: YAML mappings read key by key, quantities with units
// (aspi::core's unit parser, so a case accepts the same spellings as an aspi case).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <string>

#include "core/dimension.hpp"
#include "core/errors.hpp"
#include "dem/material.hpp"
#include "dem/packing.hpp"

namespace aspi::dem {

namespace dim = core::dim;

/// Bad input: the message names the file, line, column and key (exit code 2).
class CaseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};  // class CaseError

/// An aspi::io reading error in the case files' form "file:line:col: key: what".
CaseError case_error(const core::InputError& e);

/// The root mapping of a case file read through aspi::io: a regular file of at most `limit`
/// bytes, valid YAML without duplicate keys and with a bounded alias expansion. CaseError
/// otherwise (with the file, line and column where known).
YAML::Node load_case_yaml(const std::string& path, std::uintmax_t limit);

/// A YAML mapping whose keys are read once each; finish() rejects the keys nobody read.
class Reader {
 public:
  Reader(YAML::Node node, std::string file, std::string path)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
    if (!node_.IsMap()) fail(node_, path_.empty() ? "(top)" : path_, "must be a mapping");
  }

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key,
                         const std::string& what) const {
    const YAML::Mark m = at.Mark();
    throw CaseError(file_ + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) +
                    ": " + key + ": " + what);
  }
  std::string full(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  bool has(const std::string& key) { return static_cast<bool>(node_[key]); }
  YAML::Node get(const std::string& key, bool required) {
    allowed_.insert(key);
    YAML::Node v = node_[key];
    if (!v && required) fail(node_, full(key), "missing (required)");
    if (v && !v.IsScalar() && !v.IsMap()) fail(v, full(key), "must be a value or a mapping");
    return v;
  }
  /// A quantity with a unit ("34 kPa"), in SI, checked against `d` (core::parse_quantity).
  void quantity(const std::string& key, const core::Dimension& d, double& out,
                bool required = false) {
    const YAML::Node v = get(key, required);
    if (!v) return;
    out = quantity_of(v, full(key), d);
  }
  void number(const std::string& key, double& out, bool required = false) {
    const YAML::Node v = get(key, required);
    if (!v) return;
    try {
      out = v.as<double>();
    } catch (const YAML::Exception&) {
      fail(v, full(key), "expected a plain number (dimensionless), got '" + v.Scalar() + "'");
    }
    if (!std::isfinite(out)) fail(v, full(key), "must be finite");
  }
  template <class Int>
  void integer(const std::string& key, Int& out) {
    const YAML::Node v = get(key, false);
    if (!v) return;
    try {
      out = v.as<Int>();
    } catch (const YAML::Exception&) {
      fail(v, full(key), "expected an integer, got '" + v.Scalar() + "'");
    }
  }
  void text(const std::string& key, std::string& out, bool required = false) {
    const YAML::Node v = get(key, required);
    if (!v) return;
    if (!v.IsScalar()) fail(v, full(key), "expected text");
    out = v.Scalar();
  }
  /// A YAML sequence (empty node when absent).
  YAML::Node sequence(const std::string& key) {
    allowed_.insert(key);
    YAML::Node v = node_[key];
    if (v && !v.IsSequence()) fail(v, full(key), "must be a list");
    return v;
  }
  /// A quantity from a scalar node (inside a list).
  double quantity_of(const YAML::Node& v, const std::string& key, const core::Dimension& d) const;
  double number_of(const YAML::Node& v, const std::string& key) const {
    try {
      const double x = v.as<double>();
      if (std::isfinite(x)) return x;
    } catch (const YAML::Exception&) {
    }
    fail(v, key, "expected a plain number (dimensionless)");
  }
  Reader child_of(const YAML::Node& v, const std::string& key) const {
    return Reader(v, file_, key);
  }
  Reader child(const std::string& key, bool required = false) {
    YAML::Node v = get(key, required);
    if (!v) v = YAML::Node(YAML::NodeType::Map);
    return Reader(v, file_, full(key));
  }
  /// Rejects the keys no reader asked for, with a "did you mean" (core::closest_match).
  void finish() const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> allowed_;
};  // class Reader

/// A material mapping (density, kn_over_r, ks_over_kn, friction, rolling_stiffness,
/// rolling_strength, surface_tension) over the defaults already in m; validated.
void read_material(Reader r, Material& m);

/// specimen.gradation: [[diameter, mass fraction passing], ...] (absent: `out` stays empty).
void read_gradation(Reader& g, SizeDistribution& out);

/// The capillary mapping: model (none | willett | rabinovich | laplace_young), suction [Pa],
/// bridge_volume [m^3], contact_angle [rad].
void read_capillary(Reader& r, const YAML::Node& root, std::string& model, double& suction,
                    double& volume, double& theta);

}  // namespace aspi::dem
