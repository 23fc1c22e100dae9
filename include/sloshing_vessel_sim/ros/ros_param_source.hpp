// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// The node's private parameters as one scenario document: the whole private namespace is read
/// once from the parameter server and converted to a YAML tree (`~waves/height` becomes
/// `waves.height`), so config/default.yaml serves both the offline runner and the node through
/// the same YamlParamSource.
#pragma once

#include <ros/node_handle.h>
#include <yaml-cpp/yaml.h>

#include "sloshing_vessel_sim/config/yaml_param_source.hpp"

namespace svs_ros {

/// The tree under `private_nh`'s namespace (empty if it has no parameters).
/// rosparam reads YAML 1.1, where an exponent needs a dot and a sign: `9.7e7` or `2e4` in a
/// scenario file arrive as strings; as YAML scalars they read as the numbers they spell.
/// @throws std::runtime_error naming the parameter if a value has no YAML form (a date, binary).
YAML::Node privateParameterTree(const ros::NodeHandle& private_nh);

/// YamlParamSource over privateParameterTree(private_nh).
svs::YamlParamSource privateParameters(const ros::NodeHandle& private_nh);

}  // namespace svs_ros
