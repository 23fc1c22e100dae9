// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/ros/sea_state_conversions.hpp"

#include <limits>

namespace svs_ros {

svs::SeaStateConfig fromMsg(const sloshing_vessel_sim::SeaState& msg,
                            const svs::SeaStateConfig& base, svs::ConfigErrors& errors) {
  svs::SeaStateConfig c = base;
  if (!svs::parseSeaStateType(msg.type, &c.type))
    errors.add("sea_state.type",
               "value '" + msg.type + "' is not one of calm | regular | irregular");
  if (msg.direction != 0) c.direction = msg.direction;  // 0: keep the current direction
  c.ramp_time_s = msg.ramp_time;
  c.height_m = msg.height;
  c.period_s = msg.period;
  c.phase_rad = msg.phase;
  if (c.type == svs::SeaStateType::kIrregular &&
      !svs::parseSpectrumType(msg.spectrum, &c.spectrum.type))
    errors.add("sea_state.spectrum", "value '" + msg.spectrum +
                                         "' is not one of jonswap | pierson_moskowitz | "
                                         "bretschneider");
  if (c.spectrum.type == svs::SpectrumType::kTable && c.type == svs::SeaStateType::kIrregular)
    errors.add("sea_state.spectrum", "'table' spectra can only be given in the parameter file");
  c.spectrum.hs_m = msg.hs;
  c.spectrum.tp_s = msg.tp;
  c.spectrum.gamma = msg.gamma;
  c.components = msg.components > 100000u ? -1 : static_cast<int>(msg.components);
  c.seed = msg.seed;
  c.validate("sea_state", errors);
  return c;
}

sloshing_vessel_sim::SeaState toMsg(const svs::SeaStateConfig& c) {
  sloshing_vessel_sim::SeaState m;
  m.type = svs::seaStateTypeName(c.type);
  m.direction = static_cast<int8_t>(c.direction);
  m.ramp_time = c.ramp_time_s;
  m.height = c.height_m;
  m.period = c.period_s;
  m.phase = c.phase_rad;
  m.spectrum = svs::spectrumTypeName(c.spectrum.type);
  m.hs = c.spectrum.hs_m;
  m.tp = c.spectrum.tp_s;
  m.gamma = c.spectrum.gamma;
  m.components = static_cast<uint32_t>(c.components);
  m.seed = c.seed;
  return m;
}

}  // namespace svs_ros
