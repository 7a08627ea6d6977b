#include "io/output_dir.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "io/checkpoint.hpp"

namespace mpsflume {

namespace fs = std::filesystem;

PetscErrorCode prepare_output_directory(MPI_Comm comm, const std::string &output_dir, bool overwrite,
                                        bool restart_in_place, std::int64_t restart_step,
                                        const std::vector<std::string> &series_files) {
  PetscFunctionBeginUser;
  int rank = 0;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  // Rank 0 inspects and creates the directory; every rank then raises the same error.
  int status = 0;
  std::string detail;
  if (rank == 0) {
    std::error_code ec;
    const fs::path dir(output_dir);
    if (fs::exists(dir, ec)) {
      if (!fs::is_directory(dir, ec)) {
        status = 1;
      } else if (!fs::is_empty(dir, ec) && !overwrite && !restart_in_place) {
        status = 2;
      }
    } else if (!fs::create_directories(dir, ec) || ec) {
      status = 3;
      detail = ec.message();
    }
    if (status == 0) {
      // Probe writability now rather than after hours of simulation.
      const fs::path probe = dir / ".mpsflume_write_test";
      FILE *f = fopen(probe.c_str(), "w");
      if (!f) {
        status = 4;
      } else {
        fclose(f);
        fs::remove(probe, ec);
      }
    }
  }
  PetscCallMPI(MPI_Bcast(&status, 1, MPI_INT, 0, comm));
  const char *dir = output_dir.c_str();
  PetscCheck(status != 1, comm, PETSC_ERR_FILE_OPEN, "-output_dir %s exists and is not a directory", dir);
  PetscCheck(status != 2, comm, PETSC_ERR_FILE_OPEN,
             "-output_dir %s holds the output of an earlier run; choose another -output_dir or add -output_overwrite",
             dir);
  PetscCheck(status != 3, comm, PETSC_ERR_FILE_OPEN, "-output_dir %s cannot be created: %s", dir, detail.c_str());
  PetscCheck(status != 4, comm, PETSC_ERR_FILE_OPEN, "-output_dir %s is not writable", dir);
  if (rank == 0) {
    const fs::path dir_path(output_dir);
    if (restart_in_place) {
      // The run continues here: outputs after the checkpoint belong to an abandoned
      // continuation (e.g. one killed after writing it).
      remove_outputs_after(output_dir, restart_step);
    } else if (overwrite) {
      // Files of the earlier run that this run would not replace must not mix with it.
      std::error_code ec;
      for (const auto &entry : fs::directory_iterator(dir_path, ec)) {
        const std::string name = entry.path().filename().string();
        if (((name.rfind("step_", 0) == 0 || name.rfind("checkpoint_", 0) == 0) && entry.path().extension() == ".h5") ||
            name == "particles.xmf" || name == "summary.json" || name == "step_log.csv" ||
            name == "diagnostic_final.h5" || name == "paddle.csv" ||
            std::find(series_files.begin(), series_files.end(), name) != series_files.end())
          fs::remove(entry.path(), ec);
      }
    }
  }
  PetscFunctionReturn(0);
}

}  // namespace mpsflume
