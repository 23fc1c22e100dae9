// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/common/config_error.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace svs {
namespace {

std::string joinLines(const std::vector<std::string>& lines) {
  std::ostringstream out;
  out << "invalid configuration (" << lines.size() << (lines.size() == 1 ? " error" : " errors")
      << "):";
  for (const auto& l : lines) out << "\n  " << l;
  return out.str();
}

}  // namespace

ConfigError::ConfigError(const std::vector<std::string>& errors)
    : std::invalid_argument(joinLines(errors)), errors_(errors) {}

double roundDownToSignificantDigits(double v, int digits) {
  const double unit = std::pow(10.0, std::floor(std::log10(v)) - (digits - 1));
  return std::floor(v / unit) * unit;
}

std::string formatValue(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  // Whole numbers in plain notation ("30", "10000"), not "3e+01".
  if (v == std::floor(v) && std::abs(v) < 1e15) {
    std::snprintf(buf, sizeof(buf), "%.0f", v);
    return buf;
  }
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof(buf), "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

void ConfigErrors::add(const std::string& key, const std::string& message) {
  messages_.push_back(key + ": " + message);
}

void ConfigErrors::requireInRange(const std::string& key, double value, double lo, double hi,
                                  const std::string& unit) {
  if (std::isfinite(value) && value >= lo && value <= hi) return;
  add(key, "value " + formatValue(value) + " is outside the allowed range [" + formatValue(lo) +
               ", " + formatValue(hi) + "]" + (unit.empty() ? "" : " " + unit));
}

void ConfigErrors::requireAboveAtMost(const std::string& key, double value, double lo, double hi,
                                      const std::string& unit) {
  if (std::isfinite(value) && value > lo && value <= hi) return;
  add(key, "value " + formatValue(value) + " is outside the allowed range (" + formatValue(lo) +
               ", " + formatValue(hi) + "]" + (unit.empty() ? "" : " " + unit));
}

void ConfigErrors::requirePositive(const std::string& key, double value, const std::string& unit) {
  if (std::isfinite(value) && value > 0) return;
  add(key,
      "value " + formatValue(value) + " must be finite and > 0" + (unit.empty() ? "" : " " + unit));
}

void ConfigErrors::requireIntInRange(const std::string& key, long long value, long long lo,
                                     long long hi) {
  if (value >= lo && value <= hi) return;
  add(key, "value " + std::to_string(value) + " is outside the allowed range [" +
               std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

void ConfigErrors::throwIfAny() const {
  if (!messages_.empty()) throw ConfigError(messages_);
}

}  // namespace svs
