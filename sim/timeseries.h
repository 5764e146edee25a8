// A run's time histories as named columns: read back from timeseries.csv or taken from samples
// in memory, so reports and plots work the same on a finished run and inside a test.
#pragma once

#include <string>
#include <vector>

#include "towsim/sim/sample.h"

namespace towsim {

class Timeseries {
 public:
  Timeseries() = default;
  Timeseries(std::vector<std::string> names, std::vector<std::vector<double>> columns);

  /// The column called `name`. Throws std::out_of_range naming the missing column.
  const std::vector<double>& operator[](const std::string& name) const;
  bool Has(const std::string& name) const;
  size_t rows() const { return columns_.empty() ? 0 : columns_.front().size(); }
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
};

/// Reads a CSV written by the runner (a header of column names, then numbers; "nan" allowed), or
/// any table of that form: lines starting with '#' are comments, before the header and after.
/// Throws std::runtime_error "path:line: what" for a missing file, a short or non-numeric row.
Timeseries ReadTimeseriesCsv(const std::string& path);

/// The same columns as timeseries.csv, from samples in memory.
Timeseries TimeseriesFromSamples(const std::vector<Sample>& samples);

}  // namespace towsim
