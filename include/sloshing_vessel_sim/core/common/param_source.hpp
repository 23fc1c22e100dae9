// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// A ROS-free, format-free view of a hierarchical parameter set (dotted keys).
///
/// The offline runner reads scenario YAML files and the ROS node reads the parameter
/// server; both expose the same keys through this interface, so there is one schema and
/// one loader per module (e.g. loadSeaStateConfig) instead of two diverging parsers.
/// Implementations record type errors in a ConfigErrors and remember which keys were read,
/// so that unknown (misspelt) keys can be reported. Keys are dotted paths; a list of
/// mappings is indexed by a number part: "tanks.0.breadth".
#pragma once

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "sloshing_vessel_sim/core/common/config_error.hpp"

namespace svs {

class ParamSource {
 public:
  virtual ~ParamSource() = default;

  /// True if the key exists (and marks it as known).
  virtual bool has(const std::string& key) = 0;

  /// Reads a number; if absent returns `fallback`; on a type error records it and returns
  /// `fallback`.
  virtual double getDouble(const std::string& key, double fallback) = 0;
  virtual long long getInt(const std::string& key, long long fallback) = 0;
  virtual bool getBool(const std::string& key, bool fallback) = 0;
  virtual std::string getString(const std::string& key, const std::string& fallback) = 0;
  /// Number of entries of a list of mappings (e.g. `tanks`); 0 if absent, −1 (and an error
  /// recorded) if the key is not a list. Entry i's fields are addressed as "key.i.field".
  virtual int listSize(const std::string& key) = 0;
  /// A list of numbers, e.g. [0.0, 1.5]; empty if absent.
  virtual std::vector<double> getList(const std::string& key) = 0;
  /// A list of rows of numbers, e.g. [[omega, S], ...]; empty if absent.
  virtual std::vector<std::vector<double>> getTable(const std::string& key) = 0;

  /// Keys present in the source that no loader asked for (typos, stale keys).
  virtual std::vector<std::string> unusedKeys() const = 0;

  /// Errors found while reading (type mismatches).
  ConfigErrors& errors() { return errors_; }

 protected:
  ConfigErrors errors_;
};

}  // namespace svs
