// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/config/yaml_param_source.hpp"

#include <limits>
#include <sstream>
#include <stdexcept>

namespace svs {
namespace {

std::vector<std::string> splitKey(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream ss(key);
  std::string part;
  while (std::getline(ss, part, '.')) parts.push_back(part);
  return parts;
}

std::string describe(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "null";
}

}  // namespace

YamlParamSource YamlParamSource::fromFile(const std::string& path) {
  try {
    return YamlParamSource(YAML::LoadFile(path));
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(path + ": cannot open the scenario file");
  } catch (const YAML::ParserException& e) {
    throw std::runtime_error(path + ":" + std::to_string(e.mark.line + 1) +
                             ": YAML syntax error: " + e.msg);
  }
}

YamlParamSource YamlParamSource::fromString(const std::string& text) {
  try {
    return YamlParamSource(YAML::Load(text));
  } catch (const YAML::ParserException& e) {
    throw std::runtime_error("line " + std::to_string(e.mark.line + 1) +
                             ": YAML syntax error: " + e.msg);
  }
}

YAML::Node YamlParamSource::find(const std::string& key) const {
  // YAML::Node assignment rebinds in yaml-cpp only through reset(); walk with clones.
  YAML::Node node = YAML::Clone(root_);
  for (const auto& part : splitKey(key)) {
    YAML::Node child;
    if (node.IsMap()) {
      child = node[part];
    } else if (node.IsSequence() && !part.empty() &&
               part.find_first_not_of("0123456789") == std::string::npos) {
      const std::size_t i = std::stoul(part);
      if (i >= node.size()) return YAML::Node(YAML::NodeType::Undefined);
      child = node[i];
    } else {
      return YAML::Node(YAML::NodeType::Undefined);
    }
    if (!child.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
    node.reset(child);
  }
  return node;
}

void YamlParamSource::applyOverride(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    errors_.add("--set " + assignment, "expected dotted.key=value");
    return;
  }
  const std::string key = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::ParserException& e) {
    errors_.add("--set " + key, "value is not valid YAML: " + e.msg);
    return;
  }
  if (!root_.IsMap()) root_ = YAML::Node(YAML::NodeType::Map);
  YAML::Node node = root_;
  const auto parts = splitKey(key);
  const auto isIndex = [](const std::string& part) {
    return !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
  };
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (node.IsSequence() && isIndex(parts[i])) {  // an entry of a list of mappings
      const std::size_t k = std::stoul(parts[i]);
      if (k >= node.size()) {
        errors_.add("--set " + key, "index " + parts[i] + " is beyond the list's " +
                                        std::to_string(node.size()) + " entries");
        return;
      }
      YAML::Node child = node[k];
      node.reset(child);
      continue;
    }
    YAML::Node child = node[parts[i]];
    if (!child.IsDefined() || !(child.IsMap() || (child.IsSequence() && isIndex(parts[i + 1])))) {
      node[parts[i]] = YAML::Node(YAML::NodeType::Map);
      child = node[parts[i]];
    }
    node.reset(child);
  }
  if (node.IsSequence() && isIndex(parts.back())) {
    const std::size_t k = std::stoul(parts.back());
    if (k >= node.size()) {
      errors_.add("--set " + key, "index " + parts.back() + " is beyond the list's " +
                                      std::to_string(node.size()) + " entries");
      return;
    }
    node[k] = value;
    return;
  }
  node[parts.back()] = value;
}

bool YamlParamSource::has(const std::string& key) {
  const bool present = find(key).IsDefined() && !find(key).IsNull();
  if (present) used_.insert(key);
  return present;
}

double YamlParamSource::getDouble(const std::string& key, double fallback) {
  if (!has(key)) return fallback;
  const YAML::Node n = find(key);
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    if (s == ".nan" || s == "nan" || s == "NaN") return std::numeric_limits<double>::quiet_NaN();
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
    }
  }
  errors_.add(key, "expected a number, got " + describe(n));
  return fallback;
}

long long YamlParamSource::getInt(const std::string& key, long long fallback) {
  if (!has(key)) return fallback;
  const YAML::Node n = find(key);
  if (n.IsScalar()) {
    try {
      return n.as<long long>();
    } catch (const YAML::Exception&) {
    }
  }
  errors_.add(key, "expected an integer, got " + describe(n));
  return fallback;
}

bool YamlParamSource::getBool(const std::string& key, bool fallback) {
  if (!has(key)) return fallback;
  const YAML::Node n = find(key);
  if (n.IsScalar()) {
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
    }
  }
  errors_.add(key, "expected true or false, got " + describe(n));
  return fallback;
}

std::string YamlParamSource::getString(const std::string& key, const std::string& fallback) {
  if (!has(key)) return fallback;
  const YAML::Node n = find(key);
  if (n.IsScalar()) return n.Scalar();
  errors_.add(key, "expected a string, got " + describe(n));
  return fallback;
}

std::vector<double> YamlParamSource::getList(const std::string& key) {
  std::vector<double> out;
  if (!has(key)) return out;
  const YAML::Node n = find(key);
  if (!n.IsSequence()) {
    errors_.add(key, "expected a list of numbers, got " + describe(n));
    return out;
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    try {
      out.push_back(n[i].as<double>());
    } catch (const YAML::Exception&) {
      errors_.add(key + "[" + std::to_string(i) + "]", "expected a number, got " + describe(n[i]));
    }
  }
  return out;
}

std::vector<std::vector<double>> YamlParamSource::getTable(const std::string& key) {
  std::vector<std::vector<double>> out;
  if (!has(key)) return out;
  const YAML::Node n = find(key);
  if (!n.IsSequence()) {
    errors_.add(key, "expected a list of rows, got " + describe(n));
    return out;
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    std::vector<double> row;
    const std::string rk = key + "[" + std::to_string(i) + "]";
    if (!n[i].IsSequence()) {
      errors_.add(rk, "expected a row of numbers, got " + describe(n[i]));
      continue;
    }
    for (std::size_t j = 0; j < n[i].size(); ++j) {
      try {
        row.push_back(n[i][j].as<double>());
      } catch (const YAML::Exception&) {
        errors_.add(rk, "expected a number, got " + describe(n[i][j]));
      }
    }
    out.push_back(row);
  }
  return out;
}

int YamlParamSource::listSize(const std::string& key) {
  if (!has(key)) return 0;
  const YAML::Node n = find(key);
  if (!n.IsSequence()) {
    errors_.add(key, "expected a list, got " + describe(n));
    return -1;
  }
  return static_cast<int>(n.size());
}

void YamlParamSource::collectLeaves(const YAML::Node& node, const std::string& prefix,
                                    std::vector<std::string>* out) const {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      const std::string k = kv.first.as<std::string>();
      collectLeaves(kv.second, prefix.empty() ? k : prefix + "." + k, out);
    }
  } else if (node.IsSequence() && node.size() > 0 && node[0].IsMap()) {
    // A list of mappings (tanks, motion terms): its entries' fields are keys of their own.
    for (std::size_t i = 0; i < node.size(); ++i)
      collectLeaves(node[i], prefix + "." + std::to_string(i), out);
  } else if (!prefix.empty()) {
    out->push_back(prefix);
  }
}

std::vector<std::string> YamlParamSource::unusedKeys() const {
  std::vector<std::string> leaves, unused;
  collectLeaves(root_, "", &leaves);
  for (const auto& l : leaves)
    if (!used_.count(l)) unused.push_back(l);
  return unused;
}

}  // namespace svs
