#pragma once
// A result file's rows over [begin, end] as the waveform of one record member, and the trapezoid
// and the largest value over a waveform: shared by a case's indices (case_indices.cpp) and its
// body-fitted reference (reference_file.cpp), so both integrate the same samples alike.
#include <algorithm>
#include <limits>

#include "contract/records.hpp"
#include "indices/samples.hpp"

namespace study {

// The rows whose t lies in [begin, end] (to 1e-9 s) of a table of Record (series.csv: StepRecord,
// reference_series.csv: ReferenceRecord).
template <class Record, class T>
indices::Waveform series_wave(const contract::CsvTable& table, T Record::*member, double begin, double end) {
  const auto& t = contract::column(table, &Record::t);
  const auto& v = contract::column(table, member);
  indices::Waveform w;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    if (t[r] < begin - 1e-9 || t[r] > end + 1e-9) continue;
    w.t.push_back(t[r]);
    w.values.push_back(v[r]);
  }
  return w;
}

inline double trapezoid(const indices::Waveform& w) {
  double sum = 0;
  for (std::size_t k = 1; k < w.t.size(); ++k) sum += 0.5 * (w.t[k] - w.t[k - 1]) * (w.values[k] + w.values[k - 1]);
  return sum;
}

inline double max_of(const indices::Waveform& w) {
  double m = -std::numeric_limits<double>::infinity();
  for (double v : w.values) m = std::max(m, v);
  return m;
}

}  // namespace study
