// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/tools/time_series.hpp"

#include <ios>
#include <stdexcept>
#include <utility>

namespace svs {

void TimeSeries::setColumns(std::vector<std::string> names) {
  names_ = std::move(names);
  columns_.assign(names_.size(), {});
}

void TimeSeries::append(const std::vector<double>& row) {
  if (row.size() != names_.size())
    throw std::logic_error("TimeSeries: a row of " + std::to_string(row.size()) + " values for " +
                           std::to_string(names_.size()) + " columns");
  for (std::size_t k = 0; k < row.size(); ++k) columns_[k].push_back(row[k]);
}

std::optional<std::size_t> TimeSeries::find(const std::string& name) const {
  for (std::size_t k = 0; k < names_.size(); ++k)
    if (names_[k] == name) return k;
  return std::nullopt;
}

void TimeSeries::writeCsvHeader(std::ostream& out) const {
  for (std::size_t k = 0; k < names_.size(); ++k) out << (k ? "," : "") << names_[k];
  out << "\n";
}

void TimeSeries::writeCsvRow(std::ostream& out, std::size_t i) const {
  const std::streamsize precision = out.precision(10);
  for (std::size_t k = 0; k < columns_.size(); ++k) out << (k ? "," : "") << columns_[k][i];
  out << "\n";
  out.precision(precision);
}

}  // namespace svs
