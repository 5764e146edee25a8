#include "towsim/sim/timeseries.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "towsim/study/runner.h"

namespace towsim {
namespace {

std::vector<std::string> SplitCommas(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

}  // namespace

Timeseries::Timeseries(std::vector<std::string> names, std::vector<std::vector<double>> columns)
    : names_(std::move(names)), columns_(std::move(columns)) {
  if (names_.size() != columns_.size()) {
    throw std::invalid_argument("Timeseries: as many names as columns are needed");
  }
}

bool Timeseries::Has(const std::string& name) const {
  for (const std::string& n : names_) {
    if (n == name) return true;
  }
  return false;
}

const std::vector<double>& Timeseries::operator[](const std::string& name) const {
  for (size_t i = 0; i < names_.size(); ++i) {
    if (names_[i] == name) return columns_[i];
  }
  throw std::out_of_range("time series has no column '" + name + "'");
}

Timeseries ReadTimeseriesCsv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::string line;
  long line_no = 0;
  // Comment lines (starting with '#') may stand before the header and between rows.
  do {
    if (!std::getline(in, line)) {
      throw std::runtime_error(path + ":" + std::to_string(line_no + 1) + ": no header");
    }
    ++line_no;
  } while (line.empty() || line[0] == '#' || line == "\r");
  std::vector<std::string> names = SplitCommas(line);
  std::vector<std::vector<double>> cols(names.size());
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> cells = SplitCommas(line);
    const std::string at = path + ":" + std::to_string(line_no) + ": ";
    if (cells.size() != names.size()) {
      throw std::runtime_error(at + std::to_string(cells.size()) + " fields, the header has " +
                               std::to_string(names.size()));
    }
    for (size_t i = 0; i < cells.size(); ++i) {
      const char* begin = cells[i].c_str();
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(begin, &end);
      if (end == begin || *end != '\0' || errno == ERANGE) {
        throw std::runtime_error(at + names[i] + ": not a number: '" + cells[i] + "'");
      }
      cols[i].push_back(v);
    }
  }
  return Timeseries(std::move(names), std::move(cols));
}

Timeseries TimeseriesFromSamples(const std::vector<Sample>& samples) {
  const std::vector<SampleColumn>& columns = SampleColumns();
  std::vector<std::vector<double>> cols(columns.size());
  for (size_t i = 0; i < columns.size(); ++i) {
    cols[i].reserve(samples.size());
    for (const Sample& s : samples) cols[i].push_back(s.*columns[i].field);
  }
  return Timeseries(SampleColumnNames(), std::move(cols));
}

}  // namespace towsim
