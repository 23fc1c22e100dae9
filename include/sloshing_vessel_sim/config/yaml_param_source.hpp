// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// ParamSource over a YAML document: the offline runner's scenario files (with `--set
/// dotted.key=value` overrides) and the node's private parameters, read as one tree
/// (ros/ros_param_source.hpp). The one walker of dotted keys.
#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "sloshing_vessel_sim/core/common/param_source.hpp"

namespace svs {

class YamlParamSource : public ParamSource {
 public:
  /// @throws std::runtime_error naming the file and line on a YAML syntax error.
  static YamlParamSource fromFile(const std::string& path);
  static YamlParamSource fromString(const std::string& text);
  /// A document already parsed (or built: the node's parameter tree).
  static YamlParamSource fromNode(YAML::Node root) { return YamlParamSource(std::move(root)); }

  /// Applies "dotted.key=value" (value parsed as a YAML scalar or flow sequence); records
  /// an error if the assignment is malformed.
  void applyOverride(const std::string& assignment);

  bool has(const std::string& key) override;
  double getDouble(const std::string& key, double fallback) override;
  long long getInt(const std::string& key, long long fallback) override;
  bool getBool(const std::string& key, bool fallback) override;
  std::string getString(const std::string& key, const std::string& fallback) override;
  std::vector<std::vector<double>> getTable(const std::string& key) override;
  std::vector<double> getList(const std::string& key) override;
  int listSize(const std::string& key) override;
  std::vector<std::string> unusedKeys() const override;

 private:
  explicit YamlParamSource(YAML::Node root) : root_(std::move(root)) {}
  YAML::Node find(const std::string& key) const;  // null node if absent
  void collectLeaves(const YAML::Node& node, const std::string& prefix,
                     std::vector<std::string>* out) const;

  YAML::Node root_;
  std::set<std::string> used_;
};

}  // namespace svs
