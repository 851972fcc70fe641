// SPDX-License-Identifier: MIT
#include "io/probe_writer.hpp"

#include "io/atomic_file.hpp"
#include "io/json_writer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace mpsfsi {

namespace {

constexpr const char* kTimeColumn = "time_s";
constexpr const char* kUnitsPrefix = "# units: ";

bool valid_name(const std::string& s) {
  if (s.empty()) return false;
  return std::none_of(s.begin(), s.end(), [](char c) {
    return c == ',' || c == '"' || c == '#' || c == ' ' || c == '\t' || c == '\n' || c == '\r';
  });
}

bool valid_unit(const std::string& s) {
  return !s.empty() && std::none_of(s.begin(), s.end(), [](char c) { return c == ',' || c == '\n' || c == '\r'; });
}

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

Real parse_real(const std::string& s, const std::filesystem::path& path, std::size_t line_no) {
  if (s == "nan") return std::numeric_limits<Real>::quiet_NaN();
  if (s == "inf") return std::numeric_limits<Real>::infinity();
  if (s == "-inf") return -std::numeric_limits<Real>::infinity();
  Real x = 0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), x);
  if (res.ec != std::errc() || res.ptr != s.data() + s.size())
    throw std::runtime_error(path.string() + ":" + std::to_string(line_no) + ": '" + s + "' is not a number");
  return x;
}

}  // namespace

ProbeTable::ProbeTable(std::vector<Column> probe_columns) : columns_(std::move(probe_columns)) {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    const auto& c = columns_[i];
    if (!valid_name(c.name))
      throw std::invalid_argument("probe name '" + c.name +
                                  "' is not a valid CSV column name (no commas, quotes, '#' or spaces)");
    if (!valid_unit(c.unit)) throw std::invalid_argument("probe '" + c.name + "' has an empty or invalid unit");
    if (c.name == kTimeColumn) throw std::invalid_argument("probe name 'time_s' is reserved for the time column");
    for (std::size_t j = 0; j < i; ++j)
      if (columns_[j].name == c.name) throw std::invalid_argument("probe name '" + c.name + "' is used twice");
  }
}

void ProbeTable::add_row(Real time_s, std::span<const Real> values) {
  if (values.size() != columns_.size())
    throw std::invalid_argument("probe row has " + std::to_string(values.size()) + " values for " +
                                std::to_string(columns_.size()) + " probe columns");
  if (!times_.empty() && time_s < times_.back())
    throw std::invalid_argument("probe row at time " + shortest_real(time_s) + " s is earlier than the last row (" +
                                shortest_real(times_.back()) + " s)");
  times_.push_back(time_s);
  values_.insert(values_.end(), values.begin(), values.end());
}

void ProbeTable::drop_rows_after(Real time_s) {
  std::size_t keep = 0;
  while (keep < times_.size() && times_[keep] <= time_s) ++keep;
  times_.resize(keep);
  values_.resize(keep * columns_.size());
}

std::span<const Real> ProbeTable::row(std::size_t r) const {
  return std::span<const Real>(values_).subspan(r * columns_.size(), columns_.size());
}

std::string ProbeTable::to_csv() const {
  std::string out = kUnitsPrefix;
  out += "s";
  for (const auto& c : columns_) out += "," + c.unit;
  out += "\n";
  out += kTimeColumn;
  for (const auto& c : columns_) out += "," + c.name;
  out += "\n";
  for (std::size_t r = 0; r < times_.size(); ++r) {
    out += shortest_real(times_[r]);
    for (const Real v : row(r)) {
      out += ',';
      out += shortest_real(v);
    }
    out += '\n';
  }
  return out;
}

void ProbeTable::write_atomically(const std::filesystem::path& path) const { write_file_atomically(path, to_csv()); }

ProbeTable ProbeTable::read(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open probe table '" + path.string() + "'");
  std::string units_line, header_line;
  if (!std::getline(in, units_line) || units_line.rfind(kUnitsPrefix, 0) != 0)
    throw std::runtime_error(path.string() + ":1: expected a '# units: ...' line");
  if (!std::getline(in, header_line)) throw std::runtime_error(path.string() + ":2: missing header line");
  const auto units = split_commas(units_line.substr(std::string(kUnitsPrefix).size()));
  const auto names = split_commas(header_line);
  if (names.empty() || names[0] != kTimeColumn)
    throw std::runtime_error(path.string() + ":2: header must start with 'time_s'");
  if (units.size() != names.size())
    throw std::runtime_error(path.string() + ": " + std::to_string(units.size()) + " units for " +
                             std::to_string(names.size()) + " columns");
  std::vector<Column> cols;
  for (std::size_t i = 1; i < names.size(); ++i) cols.push_back({names[i], units[i]});
  ProbeTable table(std::move(cols));
  std::string line;
  std::size_t line_no = 2;
  std::vector<Real> values;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    const auto cells = split_commas(line);
    if (cells.size() != names.size())
      throw std::runtime_error(path.string() + ":" + std::to_string(line_no) + ": " + std::to_string(cells.size()) +
                               " cells, expected " + std::to_string(names.size()));
    values.clear();
    for (std::size_t i = 1; i < cells.size(); ++i) values.push_back(parse_real(cells[i], path, line_no));
    table.add_row(parse_real(cells[0], path, line_no), values);
  }
  return table;
}

}  // namespace mpsfsi
