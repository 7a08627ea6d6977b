#pragma once
// The per-particle fields of the output contract, declared once. The HDF5 writer, the HDF5
// reader and the XDMF writer all loop over this table, so a field added or changed here
// reaches every one of them and they cannot drift apart.

#include <cstddef>
#include <vector>

#include "core/particles.hpp"

namespace mpsflume {

// Element types that appear in output files. Kept independent of HDF5 so that the XDMF
// writer does not need the HDF5 headers.
enum class FieldType { kFloat64, kInt32, kInt64, kUInt8 };

constexpr std::size_t field_type_size(FieldType t) {
  switch (t) {
    case FieldType::kFloat64:
      return 8;
    case FieldType::kInt32:
      return 4;
    case FieldType::kInt64:
      return 8;
    case FieldType::kUInt8:
      return 1;
  }
  return 0;
}

// XDMF needs to know which field gives the node coordinates; everything else is an attribute.
enum class FieldRole { kGeometry, kAttribute };

struct OutputField {
  const char *name;  // dataset name under /particles
  FieldType type;
  int components;  // 1: dataset is N; c > 1: dataset is N x c (row-major)
  FieldRole role;
  const char *unit;  // "1" for dimensionless numbers, "" for labels and flags
  const char *description;
  // Interleaves entries [0, count) of the field's Particles arrays into `out`, which holds
  // count * components elements of `type` (no alignment required). `rank` is the writing
  // rank in the communicator of the write (the owner of these particles).
  void (*pack)(const Particles &p, std::size_t count, int rank, void *out);
  // Inverse of pack; the Particles arrays must already hold at least `count` entries.
  // Null for a field derived at write time and not part of the particle state (owner_rank):
  // readers skip it, so files written before it existed still read back.
  void (*unpack)(const void *in, std::size_t count, Particles &p);
};

// Every field of the contract, in the order they are written.
const std::vector<OutputField> &output_fields();

}  // namespace mpsflume
