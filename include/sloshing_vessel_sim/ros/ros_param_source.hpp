// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// ParamSource over the ROS parameter server: dotted scenario keys map to private
/// parameters (`waves.height` -> `~waves/height`), so config/default.yaml serves both the
/// offline runner and the node.
#pragma once

#include <ros/node_handle.h>

#include <set>
#include <string>
#include <vector>

#include "sloshing_vessel_sim/core/common/param_source.hpp"

namespace svs_ros {

class RosParamSource : public svs::ParamSource {
 public:
  explicit RosParamSource(const ros::NodeHandle& private_nh) : nh_(private_nh) {}

  bool has(const std::string& key) override;
  double getDouble(const std::string& key, double fallback) override;
  long long getInt(const std::string& key, long long fallback) override;
  bool getBool(const std::string& key, bool fallback) override;
  std::string getString(const std::string& key, const std::string& fallback) override;
  std::vector<double> getList(const std::string& key) override;
  int listSize(const std::string& key) override;
  std::vector<std::vector<double>> getTable(const std::string& key) override;
  std::vector<std::string> unusedKeys() const override;

 private:
  bool fetch(const std::string& key, XmlRpc::XmlRpcValue* value);
  static void collectLeaves(XmlRpc::XmlRpcValue& v, const std::string& prefix,
                            std::vector<std::string>* out);
  ros::NodeHandle nh_;
  std::set<std::string> used_;
};

}  // namespace svs_ros
