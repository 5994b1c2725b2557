#pragma once
// A record type's file columns, defined once: each field of a record struct is listed with its
// column name, unit and meaning next to the member it reads, so the writer (a row from a record)
// and every reader (a column of a file by member) use the same table. No column is ever found by
// position or spelled twice.
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "contract/csv.hpp"
#include "contract/error.hpp"

namespace contract {

template <class Record>
struct Field {
  std::string_view name;  // the CSV column name
  std::string_view unit;  // the CSV unit ("1": dimensionless)
  std::variant<double Record::*, long Record::*, int Record::*> member;
  std::string_view doc;   // one line, as in docs/results.md

  double value(const Record& r) const {
    return std::visit([&r](auto m) { return static_cast<double>(r.*m); }, member);
  }
};

// The columns of a record's file, in order.
template <class Record>
std::vector<CsvColumn> csv_columns(std::span<const Field<Record>> fields) {
  std::vector<CsvColumn> columns;
  for (const auto& f : fields) columns.push_back({std::string(f.name), std::string(f.unit)});
  return columns;
}

// One CSV row: the record's fields in column order.
template <class Record>
std::vector<double> csv_row(std::span<const Field<Record>> fields, const Record& record) {
  std::vector<double> row;
  row.reserve(fields.size());
  for (const auto& f : fields) row.push_back(f.value(record));
  return row;
}

// The column name of `member`; throws contract::Error if the member is not a column.
template <class Record, class T>
std::string_view column_name(std::span<const Field<Record>> fields, T Record::*member) {
  for (const auto& f : fields)
    if (const auto* m = std::get_if<T Record::*>(&f.member); m && *m == member) return f.name;
  throw Error("a record member that is not a file column was asked for");
}

}  // namespace contract
