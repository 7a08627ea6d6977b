#include "core/csv_table.hpp"

#include <filesystem>
#include <utility>

namespace mpsflume {

namespace fs = std::filesystem;

CsvTable::CsvTable(CsvTable &&other) noexcept
    : file_(std::exchange(other.file_, nullptr)), path_(std::move(other.path_)), formats_(std::move(other.formats_)) {}

CsvTable &CsvTable::operator=(CsvTable &&other) noexcept {
  if (this != &other) {
    close();
    file_ = std::exchange(other.file_, nullptr);
    path_ = std::move(other.path_);
    formats_ = std::move(other.formats_);
  }
  return *this;
}

PetscErrorCode CsvTable::open(const std::string &path, std::vector<CsvColumn> columns, std::int64_t continue_at) {
  PetscFunctionBeginUser;
  close();
  path_ = path;
  formats_.clear();
  for (const CsvColumn &c : columns) formats_.push_back(c.format);
  const fs::path file(path);
  std::error_code ec;
  if (continue_at >= 0 && fs::exists(file, ec)) {
    const auto size = fs::file_size(file, ec);
    PetscCheck(!ec && size >= static_cast<std::uintmax_t>(continue_at), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "%s is shorter than the %lld bytes it had at the checkpoint, so it was changed since; move it away "
               "to continue without its earlier rows",
               path.c_str(), static_cast<long long>(continue_at));
    fs::resize_file(file, static_cast<std::uintmax_t>(continue_at), ec);
    PetscCheck(!ec, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "Cannot truncate %s: %s", path.c_str(),
               ec.message().c_str());
    file_ = std::fopen(path.c_str(), "a");
    PetscCheck(file_, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "Cannot open %s for appending", path.c_str());
    PetscFunctionReturn(0);
  }
  file_ = std::fopen(path.c_str(), "w");
  PetscCheck(file_, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "Cannot open %s for writing", path.c_str());
  std::string header;
  for (std::size_t k = 0; k < columns.size(); ++k) header += (k ? "," : "") + columns[k].name;
  header += "\n";
  std::fputs(header.c_str(), file_);
  PetscFunctionReturn(0);
}

PetscErrorCode CsvTable::append(const double *values, std::size_t n) {
  PetscFunctionBeginUser;
  if (!file_) PetscFunctionReturn(0);
  PetscCheck(n == formats_.size(), PETSC_COMM_SELF, PETSC_ERR_PLIB, "A row of %zu values for the %zu columns of %s", n,
             formats_.size(), path_.c_str());
  for (std::size_t k = 0; k < n; ++k) {
    const char *sep = k ? "," : "";
    const CsvNumber f = formats_[k];
    switch (f.style) {
      case CsvNumber::Style::kFixed:
        std::fprintf(file_, "%s%.*f", sep, f.digits, values[k]);
        break;
      case CsvNumber::Style::kGeneral:
        std::fprintf(file_, "%s%.*g", sep, f.digits, values[k]);
        break;
      case CsvNumber::Style::kInteger:
        std::fprintf(file_, "%s%lld", sep, static_cast<long long>(values[k]));
        break;
    }
  }
  std::fputc('\n', file_);
  PetscFunctionReturn(0);
}

void CsvTable::flush() {
  if (file_) std::fflush(file_);
}

std::int64_t CsvTable::bytes() {
  if (!file_) return -1;
  std::fflush(file_);
  return static_cast<std::int64_t>(std::ftell(file_));
}

void CsvTable::close() {
  if (file_) std::fclose(file_);
  file_ = nullptr;
}

}  // namespace mpsflume
