#pragma once
// The diagnostics time series as registered columns: each column's name, unit and value are
// given together, so a column and its value cannot drift apart (a restart compares the names).
// Preparations run before the columns of a row, for values several columns share.
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "io/output_files.hpp"
#include "sim/observer.hpp"

namespace cloglb::sim {

class Diagnostics : public Observer {
 public:
  explicit Diagnostics(std::int64_t every) : every_(every) {}
  void add_column(std::string name, std::string unit, std::function<double()> value) {
    series_.columns.push_back(std::move(name));
    series_.units.push_back(std::move(unit));
    values_.push_back(std::move(value));
  }
  void add_preparation(std::function<void()> prepare) { prepare_.push_back(std::move(prepare)); }
  // Adds a row: the preparations, then every column in the order registered.
  void sample() {
    for (const auto& p : prepare_) p();
    std::vector<double> row;
    row.reserve(values_.size());
    for (const auto& v : values_) row.push_back(v());
    series_.add(std::move(row));
  }
  const io::TimeSeries& series() const { return series_; }
  // A restart continues the checkpoint's series.
  void replace_rows(const io::TimeSeries& s) { series_.rows = s.rows; }

  bool due(std::int64_t n, bool last) const override { return due_every(n, last, every_, true); }
  bool reads_moments() const override { return true; }
  void observe(std::int64_t) override { sample(); }

 private:
  std::int64_t every_;
  io::TimeSeries series_;
  std::vector<std::function<double()>> values_;
  std::vector<std::function<void()>> prepare_;
};

}  // namespace cloglb::sim
