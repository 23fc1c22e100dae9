// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/ros/ros_param_source.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace svs_ros {
namespace {

bool asNumber(XmlRpc::XmlRpcValue& v, double* out) {
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
    *out = static_cast<double>(v);
    return true;
  }
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) {
    *out = static_cast<int>(v);
    return true;
  }
  if (v.getType() == XmlRpc::XmlRpcValue::TypeString) {
    // rosparam reads YAML 1.1, where an exponent needs a dot and a sign: `9.7e7` or `2e4` in a
    // scenario file arrive as strings (the offline runner's YAML 1.2 reads them as numbers).
    // A string that is one decimal number, and nothing else, is taken as that number.
    const std::string text = static_cast<std::string>(v);
    const char* begin = text.c_str();
    char* end = nullptr;
    const double d = std::strtod(begin, &end);
    const bool decimal = text.find_first_not_of("0123456789+-.eE") == std::string::npos;
    if (!text.empty() && decimal && end == begin + text.size() && std::isfinite(d)) {
      *out = d;
      return true;
    }
  }
  return false;
}

std::string describe(XmlRpc::XmlRpcValue& v) {
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeString:
      return "'" + static_cast<std::string>(v) + "'";
    case XmlRpc::XmlRpcValue::TypeArray:
      return "a list";
    case XmlRpc::XmlRpcValue::TypeStruct:
      return "a mapping";
    default:
      return v.toXml();
  }
}

}  // namespace

bool RosParamSource::fetch(const std::string& key, XmlRpc::XmlRpcValue* value) {
  // Walk the dotted key: mapping levels are parameter namespaces; a numeric part indexes a
  // list (a list of mappings, e.g. tanks, is one XmlRpc array parameter).
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  std::string name;
  std::size_t i = 0;
  for (; i < parts.size(); ++i) {
    const bool numeric = parts[i].find_first_not_of("0123456789") == std::string::npos;
    if (numeric) break;
    name += (name.empty() ? "" : "/") + parts[i];
  }
  XmlRpc::XmlRpcValue v;
  if (!nh_.getParam(name, v)) return false;
  for (; i < parts.size(); ++i) {
    const bool numeric =
        !parts[i].empty() && parts[i].find_first_not_of("0123456789") == std::string::npos;
    if (numeric && v.getType() == XmlRpc::XmlRpcValue::TypeArray) {
      const int idx = std::stoi(parts[i]);
      if (idx >= v.size()) return false;
      XmlRpc::XmlRpcValue next = v[idx];
      v = next;
    } else if (v.getType() == XmlRpc::XmlRpcValue::TypeStruct && v.hasMember(parts[i])) {
      XmlRpc::XmlRpcValue next = v[parts[i]];
      v = next;
    } else {
      return false;
    }
  }
  *value = v;
  used_.insert(key);
  return true;
}

int RosParamSource::listSize(const std::string& key) {
  XmlRpc::XmlRpcValue v;
  if (!fetch(key, &v)) return 0;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeArray) {
    errors_.add(key, "expected a list, got " + describe(v));
    return -1;
  }
  return v.size();
}

void RosParamSource::collectLeaves(XmlRpc::XmlRpcValue& v, const std::string& prefix,
                                   std::vector<std::string>* out) {
  if (v.getType() == XmlRpc::XmlRpcValue::TypeStruct) {
    for (auto it = v.begin(); it != v.end(); ++it)
      collectLeaves(it->second, prefix + "." + it->first, out);
  } else if (v.getType() == XmlRpc::XmlRpcValue::TypeArray && v.size() > 0 &&
             v[0].getType() == XmlRpc::XmlRpcValue::TypeStruct) {
    for (int i = 0; i < v.size(); ++i) collectLeaves(v[i], prefix + "." + std::to_string(i), out);
  } else {
    out->push_back(prefix);
  }
}

bool RosParamSource::has(const std::string& key) {
  XmlRpc::XmlRpcValue v;
  return fetch(key, &v);
}

double RosParamSource::getDouble(const std::string& key, double fallback) {
  XmlRpc::XmlRpcValue v;
  if (!fetch(key, &v)) return fallback;
  double d;
  if (asNumber(v, &d)) return d;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeString && static_cast<std::string>(v) == "nan")
    return std::numeric_limits<double>::quiet_NaN();
  errors_.add(key, "expected a number, got " + describe(v));
  return fallback;
}

long long RosParamSource::getInt(const std::string& key, long long fallback) {
  XmlRpc::XmlRpcValue v;
  if (!fetch(key, &v)) return fallback;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) return static_cast<int>(v);
  // Large seeds arrive as strings or doubles from YAML; accept whole numbers.
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
    const double d = static_cast<double>(v);
    if (d == static_cast<double>(static_cast<long long>(d))) return static_cast<long long>(d);
  }
  errors_.add(key, "expected an integer, got " + describe(v));
  return fallback;
}

bool RosParamSource::getBool(const std::string& key, bool fallback) {
  XmlRpc::XmlRpcValue v;
  if (!fetch(key, &v)) return fallback;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeBoolean) return static_cast<bool>(v);
  errors_.add(key, "expected true or false, got " + describe(v));
  return fallback;
}

std::string RosParamSource::getString(const std::string& key, const std::string& fallback) {
  XmlRpc::XmlRpcValue v;
  if (!fetch(key, &v)) return fallback;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeString) return static_cast<std::string>(v);
  errors_.add(key, "expected a string, got " + describe(v));
  return fallback;
}

std::vector<double> RosParamSource::getList(const std::string& key) {
  std::vector<double> out;
  XmlRpc::XmlRpcValue v;
  if (!fetch(key, &v)) return out;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeArray) {
    errors_.add(key, "expected a list of numbers, got " + describe(v));
    return out;
  }
  for (int i = 0; i < v.size(); ++i) {
    double d;
    if (asNumber(v[i], &d))
      out.push_back(d);
    else
      errors_.add(key + "[" + std::to_string(i) + "]", "expected a number, got " + describe(v[i]));
  }
  return out;
}

std::vector<std::vector<double>> RosParamSource::getTable(const std::string& key) {
  std::vector<std::vector<double>> out;
  XmlRpc::XmlRpcValue v;
  if (!fetch(key, &v)) return out;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeArray) {
    errors_.add(key, "expected a list of rows, got " + describe(v));
    return out;
  }
  for (int i = 0; i < v.size(); ++i) {
    const std::string rk = key + "[" + std::to_string(i) + "]";
    if (v[i].getType() != XmlRpc::XmlRpcValue::TypeArray) {
      errors_.add(rk, "expected a row of numbers, got " + describe(v[i]));
      continue;
    }
    std::vector<double> row;
    for (int j = 0; j < v[i].size(); ++j) {
      double d;
      if (asNumber(v[i][j], &d))
        row.push_back(d);
      else
        errors_.add(rk, "expected a number, got " + describe(v[i][j]));
    }
    out.push_back(row);
  }
  return out;
}

std::vector<std::string> RosParamSource::unusedKeys() const {
  std::vector<std::string> names, unused;
  if (!nh_.getParamNames(names)) return unused;
  const std::string ns = nh_.getNamespace() + "/";
  for (const auto& full : names) {
    if (full.compare(0, ns.size(), ns) != 0) continue;
    std::string key = full.substr(ns.size());
    std::replace(key.begin(), key.end(), '/', '.');
    XmlRpc::XmlRpcValue v;
    std::vector<std::string> leaves;
    if (nh_.getParam(full, v))
      collectLeaves(v, key, &leaves);
    else
      leaves.push_back(key);
    for (const auto& leaf : leaves)
      if (!used_.count(leaf)) unused.push_back(leaf);
  }
  return unused;
}

}  // namespace svs_ros
