#include "io/hdf5_particles.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <utility>
#include <vector>

#include "core/collective_status.hpp"
#include "io/h5_check.hpp"
#include "io/output_fields.hpp"

namespace mpsflume {
namespace {

hid_t memory_type(FieldType t) {
  switch (t) {
    case FieldType::kFloat64:
      return H5T_NATIVE_DOUBLE;
    case FieldType::kInt32:
      return H5T_NATIVE_INT32;
    case FieldType::kInt64:
      return H5T_NATIVE_INT64;
    case FieldType::kUInt8:
      return H5T_NATIVE_UINT8;
  }
  return H5I_INVALID_HID;
}

// Fixed little-endian types on disk, so the stored types do not depend on the machine that wrote
// the file.
hid_t file_type(FieldType t) {
  switch (t) {
    case FieldType::kFloat64:
      return H5T_IEEE_F64LE;
    case FieldType::kInt32:
      return H5T_STD_I32LE;
    case FieldType::kInt64:
      return H5T_STD_I64LE;
    case FieldType::kUInt8:
      return H5T_STD_U8LE;
  }
  return H5I_INVALID_HID;
}

PetscErrorCode create_mpio_fapl(MPI_Comm comm, H5Handle &fapl) {
  PetscFunctionBeginUser;
  H5Call(fapl.id = H5Pcreate(H5P_FILE_ACCESS));
  H5Call(H5Pset_fapl_mpio(fapl.id, comm, MPI_INFO_NULL));
  PetscFunctionReturn(0);
}

PetscErrorCode create_collective_dxpl(H5Handle &dxpl) {
  PetscFunctionBeginUser;
  H5Call(dxpl.id = H5Pcreate(H5P_DATASET_XFER));
  H5Call(H5Pset_dxpl_mpio(dxpl.id, H5FD_MPIO_COLLECTIVE));
  PetscFunctionReturn(0);
}

// Attributes are metadata: every rank must make the same call with the same value.
PetscErrorCode write_scalar_attribute(hid_t loc, const char *name, hid_t disk_type, hid_t mem_type, const void *value) {
  PetscFunctionBeginUser;
  H5Handle space(H5Sclose);
  H5Call(space.id = H5Screate(H5S_SCALAR));
  H5Handle attr(H5Aclose);
  H5Call(attr.id = H5Acreate2(loc, name, disk_type, space.id, H5P_DEFAULT, H5P_DEFAULT));
  H5Call(H5Awrite(attr.id, mem_type, value));
  PetscCall(attr.close());
  PetscCall(space.close());
  PetscFunctionReturn(0);
}

// Variable-length UTF-8: h5py reads it as str (fixed-length comes back as bytes), and the text
// lives in the global heap, so an options text of any size fits.
PetscErrorCode write_string_attribute(hid_t loc, const char *name, const std::string &value) {
  PetscFunctionBeginUser;
  H5Handle type(H5Tclose);
  H5Call(type.id = H5Tcopy(H5T_C_S1));
  H5Call(H5Tset_size(type.id, H5T_VARIABLE));
  H5Call(H5Tset_cset(type.id, H5T_CSET_UTF8));
  const char *text = value.c_str();
  PetscCall(write_scalar_attribute(loc, name, type.id, type.id, &text));
  PetscCall(type.close());
  PetscFunctionReturn(0);
}

PetscErrorCode read_scalar_attribute(hid_t loc, const char *name, hid_t mem_type, void *value) {
  PetscFunctionBeginUser;
  H5Handle attr(H5Aclose);
  H5Call(attr.id = H5Aopen(loc, name, H5P_DEFAULT));
  H5Call(H5Aread(attr.id, mem_type, value));
  PetscCall(attr.close());
  PetscFunctionReturn(0);
}

// Accepts fixed-length strings too, so files written or edited by other tools still read.
PetscErrorCode read_string_attribute(hid_t loc, const char *name, std::string &value) {
  PetscFunctionBeginUser;
  H5Handle attr(H5Aclose);
  H5Call(attr.id = H5Aopen(loc, name, H5P_DEFAULT));
  H5Handle type(H5Tclose);
  H5Call(type.id = H5Aget_type(attr.id));
  H5T_class_t cls = H5T_NO_CLASS;
  H5Call(cls = H5Tget_class(type.id));
  PetscCheck(cls == H5T_STRING, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "attribute %s is not a string", name);
  htri_t variable = 0;
  H5Call(variable = H5Tis_variable_str(type.id));
  if (variable > 0) {
    // Read with the stored type itself: HDF5 has no conversion between ASCII and UTF-8.
    char *text = nullptr;
    H5Call(H5Aread(attr.id, type.id, &text));
    value = text ? text : "";
    H5Call(H5free_memory(text));
  } else {
    const std::size_t size = H5Tget_size(type.id);  // 0 is its error value
    PetscCheck(size > 0, PETSC_COMM_SELF, PETSC_ERR_LIB, "HDF5 call failed on rank %d: H5Tget_size(%s)",
               static_cast<int>(PetscGlobalRank), name);
    std::vector<char> text(size + 1, '\0');
    H5Call(H5Aread(attr.id, type.id, text.data()));
    value.assign(text.data(), strnlen(text.data(), size));
  }
  PetscCall(type.close());
  PetscCall(attr.close());
  PetscFunctionReturn(0);
}

// Selects this rank's rows [first, first + rows) of an N x components dataset, or nothing.
// Empty ranks still take part in the collective transfer, with an empty selection.
PetscErrorCode select_rows(hid_t file_space, hid_t mem_space, const hsize_t *start, const hsize_t *count,
                           hsize_t rows) {
  PetscFunctionBeginUser;
  if (rows > 0) {
    H5Call(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, count, nullptr));
  } else {
    H5Call(H5Sselect_none(file_space));
    H5Call(H5Sselect_none(mem_space));
  }
  PetscFunctionReturn(0);
}

// Collective. HDF5's collective calls must be made by every rank in the same order. A rank whose
// local call failed (a selection, a dataset handle) and returned while the others went on into
// H5Dwrite would leave them waiting inside MPI-IO for ever. So before every collective transfer,
// and after it, the ranks combine their status: if any rank failed, all return the same error
// here, and their open handles then close in the same order on every rank.
PetscErrorCode agree_on_status(MPI_Comm comm, PetscErrorCode local, const std::string &file_name, const char *dataset) {
  PetscFunctionBeginUser;
  int failed = -1;
  PetscCall(first_failed_rank(comm, local, &failed));
  PetscCheck(failed < 0, comm, PETSC_ERR_FILE_WRITE,
             "Writing %s failed on rank %d at dataset %s (that rank's message is above); every rank stopped "
             "there, the file is incomplete and was not renamed, earlier outputs and checkpoints are untouched",
             file_name.c_str(), failed, dataset);
  PetscFunctionReturn(0);
}

// Test hook, read where it acts so that no state is kept: MPSFLUME_FAIL_WRITE=RANK:TEXT makes rank
// RANK fail, as a failed local HDF5 call would, while it prepares the third particle dataset of
// every file whose base name contains TEXT (tests/validation/run_failure_check.py).
bool write_failure_injected(const std::string &file_name, int rank) {
  const char *spec = std::getenv("MPSFLUME_FAIL_WRITE");
  if (!spec) return false;
  const char *colon = std::strchr(spec, ':');
  if (!colon || colon == spec) return false;
  const std::string base = std::filesystem::path(file_name).filename().string();
  return std::atoi(spec) == rank && base.find(colon + 1) != std::string::npos;
}

// Not collective. The status of one rank's H5Dwrite as a PETSc error code, reported on that rank
// (MPI-IO returns on every rank, failed or not, so the ranks can agree right after it).
PetscErrorCode write_status(herr_t written, int rank, const char *dataset) {
  if (written >= 0) return 0;
  return PetscError(PETSC_COMM_SELF, __LINE__, PETSC_FUNCTION_NAME, __FILE__, PETSC_ERR_LIB, PETSC_ERROR_INITIAL,
                    "HDF5 call failed on rank %d: H5Dwrite of dataset %s", rank, dataset);
}

// Not collective: everything of one dataset that each rank does on its own before the transfer.
PetscErrorCode prepare_field(hid_t group, const OutputField &f, const Particles &p, int rank, std::int64_t first,
                             std::int64_t n_global, bool inject_failure, H5Handle &file_space, H5Handle &dset,
                             H5Handle &mem_space, std::vector<unsigned char> &buffer) {
  PetscFunctionBeginUser;
  const int ndims = f.components > 1 ? 2 : 1;
  const hsize_t comps = static_cast<hsize_t>(f.components);
  const hsize_t rows = static_cast<hsize_t>(p.n_owned);
  const hsize_t dims[2] = {static_cast<hsize_t>(n_global), comps};
  const hsize_t start[2] = {static_cast<hsize_t>(first), 0};
  const hsize_t count[2] = {rows, comps};

  H5Call(file_space.id = H5Screate_simple(ndims, dims, nullptr));
  H5Call(dset.id = H5Dcreate2(group, f.name, file_type(f.type), file_space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  PetscCall(write_string_attribute(dset.id, "unit", f.unit));
  PetscCall(write_string_attribute(dset.id, "description", f.description));
  PetscCheck(!inject_failure, PETSC_COMM_SELF, PETSC_ERR_LIB,
             "HDF5 call failed on rank %d: write failure injected by MPSFLUME_FAIL_WRITE", rank);

  H5Call(mem_space.id = H5Screate_simple(ndims, count, nullptr));
  PetscCall(select_rows(file_space.id, mem_space.id, start, count, rows));
  // Never hand HDF5 a null buffer, even for an empty selection.
  buffer.resize(std::max<std::size_t>(1, rows * comps * field_type_size(f.type)));
  f.pack(p, p.n_owned, rank, buffer.data());
  PetscFunctionReturn(0);
}

PetscErrorCode write_field(MPI_Comm comm, const std::string &file_name, hid_t group, hid_t dxpl, const OutputField &f,
                           const Particles &p, int rank, std::int64_t first, std::int64_t n_global, bool inject_failure,
                           std::vector<unsigned char> &buffer) {
  PetscFunctionBeginUser;
  H5Handle file_space(H5Sclose), dset(H5Dclose), mem_space(H5Sclose);
  const PetscErrorCode prepared =
      prepare_field(group, f, p, rank, first, n_global, inject_failure, file_space, dset, mem_space, buffer);
  PetscCall(agree_on_status(comm, prepared, file_name, f.name));

  // A dataset with no rows has no storage, and a collective write to it fails in HDF5 1.10
  // (undefined address) even though nothing is selected; n_global is the same on every rank,
  // so all ranks skip together.
  if (n_global > 0)
    PetscCall(agree_on_status(
        comm,
        write_status(H5Dwrite(dset.id, memory_type(f.type), mem_space.id, file_space.id, dxpl, buffer.data()), rank,
                     f.name),
        file_name, f.name));

  PetscCall(mem_space.close());
  PetscCall(dset.close());
  PetscCall(file_space.close());
  PetscFunctionReturn(0);
}

// Rank 0 writes the whole array; the others take part in the collective call with nothing.
template <typename T>
PetscErrorCode write_replicated_array(MPI_Comm comm, const std::string &file_name, hid_t group, hid_t dxpl,
                                      const char *name, hid_t disk_type, hid_t mem_type, const std::vector<T> &values,
                                      int rank) {
  PetscFunctionBeginUser;
  const hsize_t n = values.size();
  H5Handle file_space(H5Sclose);
  H5Call(file_space.id = H5Screate_simple(1, &n, nullptr));
  H5Handle dset(H5Dclose);
  H5Call(dset.id = H5Dcreate2(group, name, disk_type, file_space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  if (n > 0) {  // see write_field: an empty dataset has no storage
    H5Handle mem_space(H5Sclose);
    H5Call(mem_space.id = H5Screate_simple(1, &n, nullptr));
    const hsize_t start = 0;
    PetscCall(select_rows(file_space.id, mem_space.id, &start, &n, rank == 0 ? n : 0));
    // Only rank 0 writes bytes, so only it can fail: see agree_on_status.
    PetscCall(agree_on_status(
        comm, write_status(H5Dwrite(dset.id, mem_type, mem_space.id, file_space.id, dxpl, values.data()), rank, name),
        file_name, name));
    PetscCall(mem_space.close());
  }
  PetscCall(dset.close());
  PetscCall(file_space.close());
  PetscFunctionReturn(0);
}

PetscErrorCode write_state(MPI_Comm comm, const std::string &file_name, hid_t file, hid_t dxpl, const H5State &state,
                           int rank) {
  PetscFunctionBeginUser;
  H5Handle group(H5Gclose);
  H5Call(group.id = H5Gcreate2(file, "state", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  for (const auto &[name, v] : state.reals)
    PetscCall(write_scalar_attribute(group.id, name.c_str(), H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &v));
  for (const auto &[name, v] : state.ints)
    PetscCall(write_scalar_attribute(group.id, name.c_str(), H5T_STD_I64LE, H5T_NATIVE_INT64, &v));
  for (const auto &[name, v] : state.strings) PetscCall(write_string_attribute(group.id, name.c_str(), v));
  for (const auto &[name, v] : state.real_arrays)
    PetscCall(write_replicated_array(comm, file_name, group.id, dxpl, name.c_str(), H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                                     v, rank));
  for (const auto &[name, v] : state.int_arrays)
    PetscCall(write_replicated_array(comm, file_name, group.id, dxpl, name.c_str(), H5T_STD_I64LE, H5T_NATIVE_INT64, v,
                                     rank));
  PetscCall(group.close());
  PetscFunctionReturn(0);
}

PetscErrorCode write_file(MPI_Comm comm, const std::string &file_name, const Particles &p, double time,
                          std::int64_t step, double dt, const std::string &options_text, const H5State *state) {
  PetscFunctionBeginUser;
  const std::int64_t n_local = static_cast<std::int64_t>(p.n_owned);
  std::int64_t first = 0, n_global = 0;
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Exscan(&n_local, &first, 1, MPI_INT64_T, MPI_SUM, comm));
  if (rank == 0) first = 0;  // MPI leaves rank 0's Exscan result undefined
  PetscCallMPI(MPI_Allreduce(&n_local, &n_global, 1, MPI_INT64_T, MPI_SUM, comm));

  H5Handle fapl(H5Pclose);
  PetscCall(create_mpio_fapl(comm, fapl));
  H5Handle file(H5Fclose);
  H5Call(file.id = H5Fcreate(file_name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id));

  H5Handle root(H5Gclose);
  H5Call(root.id = H5Gopen2(file.id, "/", H5P_DEFAULT));
  PetscCall(write_scalar_attribute(root.id, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &time));
  PetscCall(write_scalar_attribute(root.id, "step", H5T_STD_I64LE, H5T_NATIVE_INT64, &step));
  PetscCall(write_scalar_attribute(root.id, "dt", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &dt));
  PetscCall(write_string_attribute(root.id, "options", options_text));

  H5Handle group(H5Gclose);
  H5Call(group.id = H5Gcreate2(file.id, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  H5Handle dxpl(H5Pclose);
  PetscCall(create_collective_dxpl(dxpl));
  std::vector<unsigned char> buffer;
  const bool inject = write_failure_injected(file_name, rank);
  int field_index = 0;
  for (const OutputField &f : output_fields())
    PetscCall(write_field(comm, file_name, group.id, dxpl.id, f, p, rank, first, n_global, field_index++ == 2 && inject,
                          buffer));
  if (state) PetscCall(write_state(comm, file_name, file.id, dxpl.id, *state, rank));

  PetscCall(dxpl.close());
  PetscCall(group.close());
  PetscCall(root.close());
  PetscCall(file.close());
  PetscCall(fapl.close());
  PetscFunctionReturn(0);
}

// Opens a field's dataset and checks it has the shape the table promises, so a file from an
// incompatible writer fails loudly instead of being misread.
PetscErrorCode open_field(hid_t group, const OutputField &f, H5Handle &dset, H5Handle &file_space, std::int64_t &rows) {
  PetscFunctionBeginUser;
  H5Call(dset.id = H5Dopen2(group, f.name, H5P_DEFAULT));
  H5Call(file_space.id = H5Dget_space(dset.id));
  int ndims = 0;
  H5Call(ndims = H5Sget_simple_extent_ndims(file_space.id));
  const int expected = f.components > 1 ? 2 : 1;
  PetscCheck(ndims == expected, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "dataset /particles/%s has %d dimensions, expected %d", f.name, ndims, expected);
  hsize_t dims[2] = {0, 0};
  H5Call(H5Sget_simple_extent_dims(file_space.id, dims, nullptr));
  PetscCheck(ndims == 1 || dims[1] == static_cast<hsize_t>(f.components), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "dataset /particles/%s has %llu components, expected %d", f.name, static_cast<unsigned long long>(dims[1]),
             f.components);
  rows = static_cast<std::int64_t>(dims[0]);
  PetscFunctionReturn(0);
}

// A write that fails for want of space leaves HDF5 1.10 with a file it can neither flush nor
// close, and it crashes when it tries again at MPI_Finalize (see shut_down_hdf5). A full disk,
// the usual cause, is therefore caught before the file is created: rank 0 compares the space
// left with the file's size (particle rows, the state, the options text) plus a margin for
// HDF5's metadata. A disk filled by someone else during the write can still fail late.
PetscErrorCode check_free_space(MPI_Comm comm, const std::string &path, const Particles &p,
                                const std::string &options_text, const H5State *state) {
  PetscFunctionBeginUser;
  std::int64_t n_local = static_cast<std::int64_t>(p.n_owned), n_global = 0;
  PetscCallMPI(MPI_Allreduce(&n_local, &n_global, 1, MPI_INT64_T, MPI_SUM, comm));
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  double need = 0, have = -1;
  if (rank == 0) {
    std::size_t row = 0;
    for (const OutputField &f : output_fields())
      row += static_cast<std::size_t>(f.components) * field_type_size(f.type);
    need = static_cast<double>(n_global) * row + 2.0 * options_text.size() + 64.0 * 1024;
    if (state) {
      for (const auto &[name, v] : state->real_arrays) need += 8.0 * v.size() + 1024;
      for (const auto &[name, v] : state->int_arrays) need += 8.0 * v.size() + 1024;
      need += 256.0 * (state->reals.size() + state->ints.size() + state->strings.size());
      for (const auto &[name, v] : state->strings) need += v.size();
    }
    std::error_code ec;
    const std::filesystem::path dir = std::filesystem::path(path).has_parent_path()
                                          ? std::filesystem::path(path).parent_path()
                                          : std::filesystem::path(".");
    const auto info = std::filesystem::space(dir, ec);
    if (!ec) have = static_cast<double>(info.available);
  }
  PetscCallMPI(MPI_Bcast(&have, 1, MPI_DOUBLE, 0, comm));
  PetscCallMPI(MPI_Bcast(&need, 1, MPI_DOUBLE, 0, comm));
  PetscCheck(have < 0 || have >= need, comm, PETSC_ERR_FILE_WRITE,
             "Not enough space to write %s: %.0f bytes left on its file system, the file needs about %.0f; "
             "earlier outputs and checkpoints are complete. Free space or choose another -output_dir, then continue "
             "with -restart from the newest checkpoint",
             path.c_str(), have, need);
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode write_particles_h5(MPI_Comm comm, const std::string &path, const Particles &p, double time,
                                  std::int64_t step, double dt, const std::string &options_text, const H5State *state) {
  PetscFunctionBeginUser;
  const std::string tmp = path + ".tmp";
  PetscCall(check_free_space(comm, path, p, options_text, state));
  PetscCall(write_file(comm, tmp, p, time, step, dt, options_text, state));

  // H5Fclose is collective, but the barrier makes explicit that no rank may still be
  // writing when the file appears under its final name.
  PetscCallMPI(MPI_Barrier(comm));
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  int rename_errno = 0;
  if (rank == 0 && std::rename(tmp.c_str(), path.c_str()) != 0) rename_errno = errno ? errno : EIO;
  // Every rank must return the same code, or the ranks would part ways at the next collective.
  PetscCallMPI(MPI_Bcast(&rename_errno, 1, MPI_INT, 0, comm));
  PetscCheck(rename_errno == 0, comm, PETSC_ERR_FILE_WRITE, "cannot rename %s to %s: %s", tmp.c_str(), path.c_str(),
             std::strerror(rename_errno));
  PetscFunctionReturn(0);
}

PetscErrorCode read_particles_h5(MPI_Comm comm, const std::string &path, Particles &p, H5Header &header) {
  PetscFunctionBeginUser;
  PetscCall(read_particles_h5_rows(comm, path, -1, 0, p, header));
  PetscFunctionReturn(0);
}

PetscErrorCode read_particles_h5_rows(MPI_Comm comm, const std::string &path, std::int64_t first_row,
                                      std::int64_t row_count, Particles &p, H5Header &header) {
  PetscFunctionBeginUser;
  PetscMPIInt rank, size;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Comm_size(comm, &size));

  H5Handle fapl(H5Pclose);
  PetscCall(create_mpio_fapl(comm, fapl));
  H5Handle file(H5Fclose);
  H5Call(file.id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.id));

  H5Header h;
  H5Handle root(H5Gclose);
  H5Call(root.id = H5Gopen2(file.id, "/", H5P_DEFAULT));
  PetscCall(read_scalar_attribute(root.id, "time", H5T_NATIVE_DOUBLE, &h.time));
  PetscCall(read_scalar_attribute(root.id, "step", H5T_NATIVE_INT64, &h.step));
  PetscCall(read_scalar_attribute(root.id, "dt", H5T_NATIVE_DOUBLE, &h.dt));
  PetscCall(read_string_attribute(root.id, "options", h.options));
  PetscCall(root.close());

  H5Handle group(H5Gclose);
  H5Call(group.id = H5Gopen2(file.id, "particles", H5P_DEFAULT));
  H5Handle dxpl(H5Pclose);
  PetscCall(create_collective_dxpl(dxpl));

  const std::vector<OutputField> &fields = output_fields();
  {
    H5Handle dset(H5Dclose), space(H5Sclose);
    PetscCall(open_field(group.id, fields.front(), dset, space, h.n_global));
    PetscCall(space.close());
    PetscCall(dset.close());
  }
  // 64-bit products: N * size overflows 32 bits long before N does.
  const std::int64_t first = first_row >= 0 ? first_row : h.n_global * rank / size;
  const std::int64_t last = first_row >= 0 ? first_row + row_count : h.n_global * (rank + 1) / size;
  PetscCheck(first >= 0 && last >= first && last <= h.n_global, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "rows %lld to %lld asked of %s, which has %lld", static_cast<long long>(first),
             static_cast<long long>(last), path.c_str(), static_cast<long long>(h.n_global));
  const std::size_t n_local = static_cast<std::size_t>(last - first);

  // Filled aside and moved in at the end, so that a failed read leaves `p` as it was.
  Particles q;
  q.resize(n_local);  // fresh entries, so `row` is -1 throughout
  q.n_owned = n_local;

  std::vector<unsigned char> buffer;
  for (const OutputField &f : fields) {
    if (!f.unpack) continue;  // derived at write time (owner_rank); older files lack it
    H5Handle dset(H5Dclose), file_space(H5Sclose);
    std::int64_t rows = 0;
    PetscCall(open_field(group.id, f, dset, file_space, rows));
    PetscCheck(rows == h.n_global, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
               "dataset /particles/%s has %lld rows but /particles/%s has %lld", f.name, static_cast<long long>(rows),
               fields.front().name, static_cast<long long>(h.n_global));
    const hsize_t comps = static_cast<hsize_t>(f.components);
    const hsize_t start[2] = {static_cast<hsize_t>(first), 0};
    const hsize_t count[2] = {static_cast<hsize_t>(n_local), comps};
    H5Handle mem_space(H5Sclose);
    H5Call(mem_space.id = H5Screate_simple(f.components > 1 ? 2 : 1, count, nullptr));
    PetscCall(select_rows(file_space.id, mem_space.id, start, count, n_local));
    if (h.n_global > 0) {  // see write_field: an empty dataset has no storage to read
      buffer.resize(std::max<std::size_t>(1, n_local * comps * field_type_size(f.type)));
      H5Call(H5Dread(dset.id, memory_type(f.type), mem_space.id, file_space.id, dxpl.id, buffer.data()));
      f.unpack(buffer.data(), n_local, q);
    }
    PetscCall(mem_space.close());
    PetscCall(file_space.close());
    PetscCall(dset.close());
  }

  PetscCall(dxpl.close());
  PetscCall(group.close());
  PetscCall(file.close());
  PetscCall(fapl.close());
  p = std::move(q);
  header = h;
  PetscFunctionReturn(0);
}

namespace {

struct StateNames {
  std::vector<std::string> attributes, datasets;
};

herr_t collect_attribute(hid_t, const char *name, const H5A_info_t *, void *data) {
  static_cast<StateNames *>(data)->attributes.emplace_back(name);
  return 0;
}

herr_t collect_link(hid_t, const char *name, const H5L_info_t *, void *data) {
  static_cast<StateNames *>(data)->datasets.emplace_back(name);
  return 0;
}

PetscErrorCode type_class_of(hid_t type, H5T_class_t *cls) {
  PetscFunctionBeginUser;
  H5Call(*cls = H5Tget_class(type));
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode read_state_h5(MPI_Comm comm, const std::string &path, H5State &state) {
  PetscFunctionBeginUser;
  H5Handle fapl(H5Pclose);
  PetscCall(create_mpio_fapl(comm, fapl));
  H5Handle file(H5Fclose);
  H5Call(file.id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.id));
  htri_t has_state = 0;
  H5Call(has_state = H5Lexists(file.id, "state", H5P_DEFAULT));
  PetscCheck(has_state > 0, PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED,
             "%s has no /state group: it is a snapshot, not a checkpoint", path.c_str());
  H5Handle group(H5Gclose);
  H5Call(group.id = H5Gopen2(file.id, "state", H5P_DEFAULT));
  StateNames names;
  H5Call(H5Aiterate2(group.id, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_attribute, &names));
  H5Call(H5Literate(group.id, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_link, &names));
  H5State s;
  for (const std::string &name : names.attributes) {
    H5Handle attr(H5Aclose), type(H5Tclose);
    H5Call(attr.id = H5Aopen(group.id, name.c_str(), H5P_DEFAULT));
    H5Call(type.id = H5Aget_type(attr.id));
    H5T_class_t cls = H5T_NO_CLASS;
    PetscCall(type_class_of(type.id, &cls));
    PetscCall(type.close());
    PetscCall(attr.close());
    if (cls == H5T_FLOAT)
      PetscCall(read_scalar_attribute(group.id, name.c_str(), H5T_NATIVE_DOUBLE, &s.reals[name]));
    else if (cls == H5T_INTEGER)
      PetscCall(read_scalar_attribute(group.id, name.c_str(), H5T_NATIVE_INT64, &s.ints[name]));
    else
      PetscCall(read_string_attribute(group.id, name.c_str(), s.strings[name]));
  }
  for (const std::string &name : names.datasets) {
    H5Handle dset(H5Dclose), type(H5Tclose), space(H5Sclose);
    H5Call(dset.id = H5Dopen2(group.id, name.c_str(), H5P_DEFAULT));
    H5Call(type.id = H5Dget_type(dset.id));
    H5Call(space.id = H5Dget_space(dset.id));
    H5T_class_t cls = H5T_NO_CLASS;
    PetscCall(type_class_of(type.id, &cls));
    hssize_t n = 0;
    H5Call(n = H5Sget_simple_extent_npoints(space.id));
    // Independent reads: every rank wants the whole (small) array.
    if (cls == H5T_FLOAT) {
      std::vector<double> &v = s.real_arrays[name];
      v.resize(static_cast<std::size_t>(n));
      if (n > 0) H5Call(H5Dread(dset.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()));
    } else {
      std::vector<std::int64_t> &v = s.int_arrays[name];
      v.resize(static_cast<std::size_t>(n));
      if (n > 0) H5Call(H5Dread(dset.id, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()));
    }
    PetscCall(space.close());
    PetscCall(type.close());
    PetscCall(dset.close());
  }
  PetscCall(group.close());
  PetscCall(file.close());
  PetscCall(fapl.close());
  state = std::move(s);
  PetscFunctionReturn(0);
}

void shut_down_hdf5() {
  // HDF5's own report of the failed flush was printed with the error; another would repeat it.
  (void)H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  (void)H5close();
}

}  // namespace mpsflume
