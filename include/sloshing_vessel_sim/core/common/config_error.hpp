// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// Collecting and reporting configuration errors.
///
/// Every configuration struct in the core has a `validate(ConfigErrors&)` that appends one
/// message per bad field, naming the field (dotted scenario key), the value and the allowed
/// range. Callers collect all errors first and then throw once, so a user sees every mistake
/// in one run (project rule: a bad configuration is refused with every bad field reported at once).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace svs {

/// Thrown when a configuration is invalid; what() lists every error, one per line.
class ConfigError : public std::invalid_argument {
 public:
  explicit ConfigError(const std::vector<std::string>& errors);
  /// The individual messages, in the order they were found.
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  std::vector<std::string> errors_;
};

/// Accumulates validation messages with a common key prefix.
class ConfigErrors {
 public:
  ConfigErrors() = default;

  /// Free-form message about `key` (full dotted key, no prefix applied).
  void add(const std::string& key, const std::string& message);

  /// `key` must be finite and lie in [lo, hi] (closed interval).
  void requireInRange(const std::string& key, double value, double lo, double hi,
                      const std::string& unit);
  /// `key` must be finite and > lo, and <= hi.
  void requireAboveAtMost(const std::string& key, double value, double lo, double hi,
                          const std::string& unit);
  /// `key` must be finite and > 0.
  void requirePositive(const std::string& key, double value, const std::string& unit);
  /// `key` (an integer) must lie in [lo, hi].
  void requireIntInRange(const std::string& key, long long value, long long lo, long long hi);

  bool empty() const { return messages_.empty(); }
  const std::vector<std::string>& messages() const { return messages_; }
  /// Throws ConfigError listing every message if any were recorded.
  void throwIfAny() const;

 private:
  std::vector<std::string> messages_;
};

/// Formats a double for messages: shortest round-trippable form ("0.1", "1e-09", "nan").
std::string formatValue(double v);
/// v > 0 rounded down to `digits` significant digits (a limit quoted to the user stays true).
double roundDownToSignificantDigits(double v, int digits);

}  // namespace svs
