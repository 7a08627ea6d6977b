#include "io/output_fields.hpp"

#include <cstdint>
#include <cstring>
#include <tuple>
#include <type_traits>
#include <utility>

namespace mpsflume {
namespace {

template <auto Member>
using member_value_t =
    typename std::remove_cv_t<std::remove_reference_t<decltype(std::declval<const Particles &>().*Member)>>::value_type;

template <typename T>
constexpr FieldType field_type_of() {
  if constexpr (std::is_same_v<T, double>) {
    return FieldType::kFloat64;
  } else if constexpr (std::is_same_v<T, std::int32_t>) {
    return FieldType::kInt32;
  } else if constexpr (std::is_same_v<T, std::int64_t>) {
    return FieldType::kInt64;
  } else {
    static_assert(std::is_same_v<T, std::uint8_t>, "no FieldType for this Particles array");
    return FieldType::kUInt8;
  }
}

// One field built from one or more Particles arrays (its components). Type and component
// count are derived from the arrays themselves, so the table cannot declare them wrongly.
template <auto... Members>
struct Components {
  using T = std::tuple_element_t<0, std::tuple<member_value_t<Members>...>>;
  static_assert((std::is_same_v<T, member_value_t<Members>> && ...),
                "all components of one field must share an element type");
  static constexpr std::size_t count = sizeof...(Members);

  // memcpy because the I/O buffer is raw bytes; the compiler turns it into plain moves.
  static void pack(const Particles &p, std::size_t n, int /*rank*/, void *out) {
    auto *dst = static_cast<unsigned char *>(out);
    for (std::size_t i = 0; i < n; ++i) {
      std::size_t c = 0;
      ((std::memcpy(dst + (i * count + c++) * sizeof(T), &(p.*Members)[i], sizeof(T))), ...);
    }
  }

  static void unpack(const void *in, std::size_t n, Particles &p) {
    const auto *src = static_cast<const unsigned char *>(in);
    for (std::size_t i = 0; i < n; ++i) {
      std::size_t c = 0;
      ((std::memcpy(&(p.*Members)[i], src + (i * count + c++) * sizeof(T), sizeof(T))), ...);
    }
  }
};

template <auto... Members>
OutputField make_field(const char *name, FieldRole role, const char *unit, const char *description) {
  using C = Components<Members...>;
  return OutputField{
      name, field_type_of<typename C::T>(), static_cast<int>(C::count), role, unit, description, &C::pack, &C::unpack};
}

// owner_rank: the rank that held the particle when the file was written. Not state: a
// reader (restart) gets its owners from the decomposition, not from the file.
void pack_owner_rank(const Particles & /*p*/, std::size_t n, int rank, void *out) {
  const std::int32_t value = rank;
  auto *dst = static_cast<unsigned char *>(out);
  for (std::size_t i = 0; i < n; ++i) std::memcpy(dst + i * sizeof value, &value, sizeof value);
}

}  // namespace

const std::vector<OutputField> &output_fields() {
  static const std::vector<OutputField> fields = {
      make_field<&Particles::x, &Particles::y>("position", FieldRole::kGeometry, "m", "particle position (x, y)"),
      make_field<&Particles::u, &Particles::v>("velocity", FieldRole::kAttribute, "m/s", "particle velocity (u, v)"),
      make_field<&Particles::p>("pressure", FieldRole::kAttribute, "Pa", "particle pressure"),
      make_field<&Particles::n>("number_density", FieldRole::kAttribute, "1",
                                "particle number density (dimensionless) at the density radius"),
      make_field<&Particles::kind>("kind", FieldRole::kAttribute, "",
                                   "particle kind: 0 fluid, 1 wall, 2 dummy, 3 wavemaker wall, "
                                   "4 wavemaker dummy"),
      make_field<&Particles::free_surface>("free_surface", FieldRole::kAttribute, "",
                                           "1 where the particle is on the free surface, else 0"),
      make_field<&Particles::permeable>("permeable", FieldRole::kAttribute, "",
                                        "1 where the particle is flagged permeable, else 0"),
      make_field<&Particles::id>("id", FieldRole::kAttribute, "",
                                 "stable global particle id (file order is not id order)"),
      OutputField{"owner_rank", FieldType::kInt32, 1, FieldRole::kAttribute, "",
                  "MPI rank that owned the particle when the file was written (not read back)", &pack_owner_rank,
                  nullptr},
  };
  return fields;
}

}  // namespace mpsflume
