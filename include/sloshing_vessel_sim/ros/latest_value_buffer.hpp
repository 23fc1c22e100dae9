// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// Hands a validated command from a ROS callback thread to the stepping thread. Only the
/// latest value is kept: callbacks never touch solver state.
#pragma once

#include <mutex>
#include <optional>
#include <utility>

namespace svs_ros {

template <typename T>
class LatestValueBuffer {
 public:
  void put(T value) {
    std::lock_guard<std::mutex> lock(mutex_);
    value_ = std::move(value);
  }
  /// Removes and returns the pending value, if any.
  std::optional<T> take() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::optional<T> out;
    out.swap(value_);
    return out;
  }

 private:
  std::mutex mutex_;
  std::optional<T> value_;
};

}  // namespace svs_ros
