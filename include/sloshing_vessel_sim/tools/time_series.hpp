// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// The record of a run: named columns, one row per output time (docs/outputs.md). `vessel_sim
/// run` writes it to timeseries.csv as it grows; `sweep` analyses the same record in memory.
#pragma once

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace svs {

class TimeSeries {
 public:
  /// Starts the record with these column names (the first is the time t [s]).
  void setColumns(std::vector<std::string> names);
  /// Appends one row; @throws std::logic_error if its length is not the number of columns.
  void append(const std::vector<double>& row);

  const std::vector<std::string>& names() const { return names_; }
  std::size_t rows() const { return columns_.empty() ? 0 : columns_[0].size(); }
  const std::vector<double>& column(std::size_t k) const { return columns_.at(k); }
  /// The index of the column called `name`, if any.
  std::optional<std::size_t> find(const std::string& name) const;

  /// CSV: the header line, and row i (10 significant digits; nan as "nan").
  void writeCsvHeader(std::ostream& out) const;
  void writeCsvRow(std::ostream& out, std::size_t i) const;

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
};

}  // namespace svs
