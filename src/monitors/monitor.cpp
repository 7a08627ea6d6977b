#include "monitors/monitor.hpp"

namespace mpsflume {
namespace {

template <typename Map>
PetscErrorCode lookup(const Map &m, const char *name, const std::string &path, typename Map::mapped_type *value) {
  PetscFunctionBeginUser;
  const auto it = m.find(name);
  PetscCheck(it != m.end(), PETSC_COMM_SELF, PETSC_ERR_FILE_UNEXPECTED, "checkpoint %s has no /state/%s", path.c_str(),
             name);
  *value = it->second;
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode state_value(const H5State &state, const char *name, const std::string &path, double *value) {
  return lookup(state.reals, name, path, value);
}

PetscErrorCode state_value(const H5State &state, const char *name, const std::string &path, std::int64_t *value) {
  return lookup(state.ints, name, path, value);
}

PetscErrorCode state_value(const H5State &state, const char *name, const std::string &path,
                           std::vector<double> *value) {
  return lookup(state.real_arrays, name, path, value);
}

double state_value_or(const H5State &state, const char *name, double fallback) {
  const auto it = state.reals.find(name);
  return it != state.reals.end() ? it->second : fallback;
}

std::int64_t state_value_or(const H5State &state, const char *name, std::int64_t fallback) {
  const auto it = state.ints.find(name);
  return it != state.ints.end() ? it->second : fallback;
}

}  // namespace mpsflume
