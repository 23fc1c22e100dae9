// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/ros/ros_param_source.hpp"

#include <stdexcept>
#include <string>

#include "sloshing_vessel_sim/core/common/config_error.hpp"

namespace svs_ros {
namespace {

YAML::Node toYaml(XmlRpc::XmlRpcValue& v, const std::string& name) {
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return YAML::Node(static_cast<bool>(v) ? "true" : "false");
    case XmlRpc::XmlRpcValue::TypeInt:
      return YAML::Node(std::to_string(static_cast<int>(v)));
    case XmlRpc::XmlRpcValue::TypeDouble:
      return YAML::Node(svs::formatValue(static_cast<double>(v)));  // round-trips exactly
    case XmlRpc::XmlRpcValue::TypeString:
      return YAML::Node(static_cast<std::string>(v));
    case XmlRpc::XmlRpcValue::TypeArray: {
      YAML::Node seq(YAML::NodeType::Sequence);
      for (int i = 0; i < v.size(); ++i)
        seq.push_back(toYaml(v[i], name + "." + std::to_string(i)));
      return seq;
    }
    case XmlRpc::XmlRpcValue::TypeStruct: {
      YAML::Node map(YAML::NodeType::Map);
      for (auto it = v.begin(); it != v.end(); ++it)
        map[it->first] = toYaml(it->second, name.empty() ? it->first : name + "." + it->first);
      return map;
    }
    default:
      throw std::runtime_error(name + ": a parameter of a type a scenario cannot hold (" +
                               v.toXml() + ")");
  }
}

}  // namespace

YAML::Node privateParameterTree(const ros::NodeHandle& private_nh) {
  XmlRpc::XmlRpcValue all;
  if (!private_nh.getParam(private_nh.getNamespace(), all) ||
      all.getType() != XmlRpc::XmlRpcValue::TypeStruct)
    return YAML::Node(YAML::NodeType::Map);
  return toYaml(all, "");
}

svs::YamlParamSource privateParameters(const ros::NodeHandle& private_nh) {
  return svs::YamlParamSource::fromNode(privateParameterTree(private_nh));
}

}  // namespace svs_ros
