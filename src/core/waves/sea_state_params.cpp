// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/waves/sea_state_params.hpp"

#include <limits>

namespace svs {
namespace {

// Reads an integer that must fit an int; a value beyond that is reported here, with the
// value as given, and the default kept (so validate() does not report it a second time).
int narrowInt(ParamSource& p, const std::string& key, int fallback, ConfigErrors& errors) {
  const long long v = p.getInt(key, fallback);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    errors.add(key, "value " + std::to_string(v) + " is far outside its allowed range");
    return fallback;
  }
  return static_cast<int>(v);
}

}  // namespace

SeaStateConfig loadSeaStateConfig(ParamSource& p, const std::string& prefix,
                                  const SeaStateConfig& defaults, ConfigErrors& errors) {
  SeaStateConfig c = defaults;
  const auto key = [&prefix](const char* name) { return prefix + "." + name; };

  const std::string type = p.getString(key("type"), seaStateTypeName(c.type));
  if (!parseSeaStateType(type, &c.type))
    errors.add(key("type"), "value '" + type + "' is not one of calm | regular | irregular");
  c.direction = narrowInt(p, key("direction"), c.direction, errors);
  c.ramp_time_s = p.getDouble(key("ramp_time"), c.ramp_time_s);

  c.height_m = p.getDouble(key("height"), c.height_m);
  c.period_s = p.getDouble(key("period"), c.period_s);
  c.phase_rad = p.getDouble(key("phase"), c.phase_rad);

  const std::string spectrum = p.getString(key("spectrum"), spectrumTypeName(c.spectrum.type));
  if (!parseSpectrumType(spectrum, &c.spectrum.type))
    errors.add(key("spectrum"), "value '" + spectrum +
                                    "' is not one of jonswap | pierson_moskowitz | "
                                    "bretschneider | table");
  c.spectrum.hs_m = p.getDouble(key("hs"), c.spectrum.hs_m);
  c.spectrum.tp_s = p.getDouble(key("tp"), c.spectrum.tp_s);
  c.spectrum.gamma = p.getDouble(key("gamma"), c.spectrum.gamma);
  c.spectrum.sigma_a = p.getDouble(key("sigma_a"), c.spectrum.sigma_a);
  c.spectrum.sigma_b = p.getDouble(key("sigma_b"), c.spectrum.sigma_b);
  if (p.has(key("table"))) {
    c.spectrum.table_omega_rad_s.clear();
    c.spectrum.table_s_m2s.clear();
    const auto rows = p.getTable(key("table"));
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].size() != 2) {
        errors.add(key("table") + "[" + std::to_string(i) + "]",
                   "has " + std::to_string(rows[i].size()) +
                       " entries; each row must be [omega rad/s, S m^2 s/rad]");
        continue;
      }
      c.spectrum.table_omega_rad_s.push_back(rows[i][0]);
      c.spectrum.table_s_m2s.push_back(rows[i][1]);
    }
  }
  c.components = narrowInt(p, key("components"), c.components, errors);
  const long long seed = p.getInt(key("seed"), static_cast<long long>(c.seed));
  if (seed < 0)
    errors.add(key("seed"), "value " + std::to_string(seed) + " must be >= 0");
  else
    c.seed = static_cast<std::uint64_t>(seed);
  c.omega_min_factor = p.getDouble(key("omega_min_factor"), c.omega_min_factor);
  c.omega_max_factor = p.getDouble(key("omega_max_factor"), c.omega_max_factor);
  c.jitter = p.getDouble(key("jitter"), c.jitter);

  c.validate(prefix, errors);
  return c;
}

}  // namespace svs
