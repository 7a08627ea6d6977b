#include "core/option_table.hpp"

#include <cstdio>
#include <cstring>

#include "core/check_range.hpp"
#include "core/integer_options.hpp"

namespace mpsflume {

namespace {
// %g as people write numbers (1, not PETSc's "1."), as core/check_range.hpp does.
std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

bool has_unit(const OptionKey &key) {
  return key.unit && key.unit[0] != '\0';
}

std::string bound_text(const OptionKey &key, const Bound &b, double given_value, bool with_values) {
  if (!b.given) return number(b.value);
  std::string text = b.given;
  if (with_values) {
    text += " = " + number(given_value);
    // A pure number's "-" would read as a minus sign.
    if (has_unit(key) && std::strcmp(key.unit, "-") != 0) text += std::string(" ") + key.unit;
  }
  return text;
}

const char *below(const Bound &b) {
  return b.kind == Bound::Kind::kOpen ? " < " : " <= ";
}
const char *above(const Bound &b) {
  return b.kind == Bound::Kind::kOpen ? " > " : " >= ";
}

// Each comparison says "the value is inside", so a NaN bound fails it too.
bool within(const Bound &b, double bound_value, double value, bool is_lower) {
  const double limit = b.given ? bound_value : b.value;
  switch (b.kind) {
    case Bound::Kind::kAbsent:
      return true;
    case Bound::Kind::kOpen:
      return is_lower ? value > limit : value < limit;
    case Bound::Kind::kClosed:
      return is_lower ? value >= limit : value <= limit;
  }
  return false;
}
}  // namespace

std::string range_text(const OptionKey &key, const BoundValues *given) {
  const std::string name = key.key[0] == '-' ? key.key + 1 : key.key;
  const bool with_values = given != nullptr;
  const std::string lower = bound_text(key, key.lower, given ? given->lower : NAN, with_values);
  const std::string upper = bound_text(key, key.upper, given ? given->upper : NAN, with_values);
  const bool has_lower = key.lower.kind != Bound::Kind::kAbsent, has_upper = key.upper.kind != Bound::Kind::kAbsent;
  if (has_lower && has_upper) return lower + below(key.lower) + name + below(key.upper) + upper;
  if (has_lower) return name + above(key.lower) + lower;
  if (has_upper) return name + below(key.upper) + upper;
  return "any finite " + name;
}

std::string help_text(const OptionKey &key) {
  std::string text = key.help;
  if (has_unit(key)) text += std::string(" [") + key.unit + "]";
  return text + ", " + range_text(key);
}

bool in_range(const OptionKey &key, double value, const BoundValues &given) {
  return std::isfinite(value) && within(key.lower, given.lower, value, true) &&
         within(key.upper, given.upper, value, false);
}

PetscErrorCode read_option(PetscOptionItems *PetscOptionsObject, const OptionKey &key, PetscReal *value) {
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsReal(key.key, help_text(key).c_str(), nullptr, *value, value, nullptr));
  PetscFunctionReturn(0);
}

PetscErrorCode read_option(PetscOptionItems *PetscOptionsObject, const OptionKey &key, PetscInt *value) {
  PetscFunctionBeginUser;
  PetscCall(options_int(PetscOptionsObject, key.key, help_text(key).c_str(), nullptr, *value, value, nullptr));
  PetscFunctionReturn(0);
}

PetscErrorCode check_option(MPI_Comm comm, const OptionKey &key, double value, const BoundValues &given) {
  PetscFunctionBeginUser;
  MPSFLUME_CHECK_RANGE(comm, in_range(key, value, given), key.key, value, "%s", range_text(key, &given).c_str());
  PetscFunctionReturn(0);
}

}  // namespace mpsflume
