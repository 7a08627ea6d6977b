#pragma once
// A CSV series of numbers: a header line of column names, then one line per row, each column
// printed in its own printf format (which post-processing scripts and the validation tests
// read back, so a format is part of the file's definition). One rank writes the file; on the
// others the table is never opened and takes every row as a no-op, so the code that computes
// a row collectively does not branch on the rank. A restart continues a table from the size
// its checkpoint recorded (docs/restart.md).

#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <vector>

#include <petscsys.h>

namespace mpsflume {

// How a column prints its value: %.<digits>f, %.<digits>g, or %lld of the value (integer
// columns take counts, exact in a double).
struct CsvNumber {
  enum class Style { kFixed, kGeneral, kInteger };
  Style style = Style::kGeneral;
  int digits = 6;

  static constexpr CsvNumber fixed(int digits) { return {Style::kFixed, digits}; }
  static constexpr CsvNumber general(int digits) { return {Style::kGeneral, digits}; }
  static constexpr CsvNumber integer() { return {Style::kInteger, 0}; }
};

struct CsvColumn {
  std::string name;
  CsvNumber format;
};

class CsvTable {
 public:
  CsvTable() = default;
  CsvTable(const CsvTable &) = delete;
  CsvTable &operator=(const CsvTable &) = delete;
  CsvTable(CsvTable &&other) noexcept;
  CsvTable &operator=(CsvTable &&other) noexcept;
  ~CsvTable() { close(); }

  // Not collective (errors on PETSC_COMM_SELF). Starts the file at `path` afresh with the
  // header of `columns`; with `continue_at` >= 0 and the file present, continues it instead as
  // it was when it was `continue_at` bytes long: rows written after that (by a run that went
  // on past its checkpoint) are cut off, and the header is not written again.
  PetscErrorCode open(const std::string &path, std::vector<CsvColumn> columns, std::int64_t continue_at = -1);
  bool is_open() const { return file_ != nullptr; }

  // One row, a value per column (a wrong count is an error); ignored by a table not open.
  PetscErrorCode append(std::initializer_list<double> values) { return append(values.begin(), values.size()); }
  PetscErrorCode append(const std::vector<double> &values) { return append(values.data(), values.size()); }
  PetscErrorCode append(const double *values, std::size_t n);

  // Rows are buffered until the stream flushes them; flush() makes the file on disk hold all
  // rows so far (a reader, a failure that follows).
  void flush();
  // The file's size with every row so far, what a checkpoint records; -1 when not open.
  std::int64_t bytes();
  void close();

 private:
  std::FILE *file_ = nullptr;
  std::string path_;
  std::vector<CsvNumber> formats_;
};

}  // namespace mpsflume
