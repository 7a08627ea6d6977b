#pragma once
// A key of the options database described once: its name, help sentence, unit and allowed
// range. The help text -help shows and the check after the options block are both composed
// from that one description, so the range a user reads is the range the reader enforces
// (written twice, they had drifted apart: -ppe_compressibility's help said ">= 0", its check
// "< 1e-3").
//
// A reader keeps a table of its keys next to it (core/params.cpp): one OptionRow per key,
// naming the field of the reader's struct the key fills. Its default is that field's initial
// value, so the struct stays the one place of the defaults.

#include <cmath>
#include <cstddef>
#include <string>
#include <variant>

#include <petscsys.h>

namespace mpsflume {

// One end of a range. A bound whose `given` is set is another value known only when the key
// is read (dt_max for dt_min, 0.25 d0 for -perturb_positions): `given` is how the range
// writes it, the reader supplies its value.
struct Bound {
  enum class Kind { kAbsent, kOpen, kClosed };
  Kind kind = Kind::kAbsent;
  double value = 0;
  const char *given = nullptr;
};

inline constexpr Bound kNoBound{};
constexpr Bound exclusive(double value) {
  return {Bound::Kind::kOpen, value, nullptr};
}
constexpr Bound inclusive(double value) {
  return {Bound::Kind::kClosed, value, nullptr};
}
constexpr Bound exclusive_of(const char *given) {
  return {Bound::Kind::kOpen, 0, given};
}
constexpr Bound inclusive_of(const char *given) {
  return {Bound::Kind::kClosed, 0, given};
}

// `unit` is what the help shows in brackets ("m", "d0", "-" for a pure number); nullptr: no
// brackets. Whatever the bounds, the value must be finite: NaN and infinities are out of
// every range.
struct OptionKey {
  const char *key;   // "-dt_min"
  const char *help;  // one sentence, without unit or range
  const char *unit;
  Bound lower, upper;
};

// The values of a key's bounds given at read time; a bound left NaN fails every value, so a
// reader that forgets to supply it is stopped, not let through.
struct BoundValues {
  double lower = NAN, upper = NAN;
};

// "0 < dt_min <= dt_max"; with `given`, the bounds given at read time carry their values
// and the key's unit: "0 < dt_min <= dt_max = 0.001 s".
std::string range_text(const OptionKey &key, const BoundValues *given = nullptr);
// "<help> [<unit>], <range>", the text -help shows.
std::string help_text(const OptionKey &key);
bool in_range(const OptionKey &key, double value, const BoundValues &given = {});

// PetscOptionsReal and the project's integer reader (core/integer_options.hpp) with the
// composed help text; called inside PetscOptionsBegin/End, *value in: the default, out: the value.
PetscErrorCode read_option(PetscOptionItems *PetscOptionsObject, const OptionKey &key, PetscReal *value);
PetscErrorCode read_option(PetscOptionItems *PetscOptionsObject, const OptionKey &key, PetscInt *value);
// Collective on comm (option values are the same on every rank). Raises the range error of
// core/check_range.hpp: "Option -KEY = VALUE is out of range: allowed RANGE".
PetscErrorCode check_option(MPI_Comm comm, const OptionKey &key, double value, const BoundValues &given = {});

// A row of a reader's table: the key and the field of the reader's struct P it fills.
// `given` computes the bounds given at read time from the fields read before the check
// (dt_max for dt_min); nullptr when the key has none.
template <class P>
struct OptionRow {
  OptionKey key;
  std::variant<PetscReal P::*, PetscInt P::*> field;
  BoundValues (*given)(const P &) = nullptr;
};

namespace option_table_detail {
template <class P>
PetscErrorCode read_row(PetscOptionItems *PetscOptionsObject, const OptionRow<P> &row, P &p) {
  PetscFunctionBeginUser;
  PetscCall(std::visit([&](auto member) { return read_option(PetscOptionsObject, row.key, &(p.*member)); }, row.field));
  PetscFunctionReturn(0);
}

template <class P>
PetscErrorCode check_row(MPI_Comm comm, const OptionRow<P> &row, const P &p) {
  PetscFunctionBeginUser;
  const double value = std::visit([&](auto member) { return static_cast<double>(p.*member); }, row.field);
  PetscCall(check_option(comm, row.key, value, row.given ? row.given(p) : BoundValues{}));
  PetscFunctionReturn(0);
}

// A field without a row is a slip of the code, not of the user: it fails on every run.
template <class P, std::size_t N, class Member>
PetscErrorCode find_row(MPI_Comm comm, const OptionRow<P> (&rows)[N], Member P::*member, const OptionRow<P> **row) {
  PetscFunctionBeginUser;
  *row = nullptr;
  for (const auto &r : rows)
    if (const auto *m = std::get_if<Member P::*>(&r.field); m && *m == member) *row = &r;
  PetscCheck(*row, comm, PETSC_ERR_PLIB, "No row of the option table fills this field");
  PetscFunctionReturn(0);
}
}  // namespace option_table_detail

// Every row of the table, in its order (the order -help lists them in).
template <class P, std::size_t N>
PetscErrorCode read_options(PetscOptionItems *PetscOptionsObject, const OptionRow<P> (&rows)[N], P &p) {
  PetscFunctionBeginUser;
  for (const auto &row : rows) PetscCall(option_table_detail::read_row(PetscOptionsObject, row, p));
  PetscFunctionReturn(0);
}

// The one row filling `member`: for a reader whose keys -help lists among others (choices,
// flags) that are not in the table.
template <class P, std::size_t N, class Member>
PetscErrorCode read_option(PetscOptionItems *PetscOptionsObject, const OptionRow<P> (&rows)[N], Member P::*member,
                           P &p) {
  PetscFunctionBeginUser;
  const OptionRow<P> *row = nullptr;
  PetscCall(option_table_detail::find_row(PetscOptionsObject->comm, rows, member, &row));
  PetscCall(option_table_detail::read_row(PetscOptionsObject, *row, p));
  PetscFunctionReturn(0);
}

// Collective. The first key out of its range, in the table's order, raises the error.
template <class P, std::size_t N>
PetscErrorCode check_options(MPI_Comm comm, const OptionRow<P> (&rows)[N], const P &p) {
  PetscFunctionBeginUser;
  for (const auto &row : rows) PetscCall(option_table_detail::check_row(comm, row, p));
  PetscFunctionReturn(0);
}

// Collective. The one row filling `member`: for a key checked only in some cases.
template <class P, std::size_t N, class Member>
PetscErrorCode check_option(MPI_Comm comm, const OptionRow<P> (&rows)[N], Member P::*member, const P &p) {
  PetscFunctionBeginUser;
  const OptionRow<P> *row = nullptr;
  PetscCall(option_table_detail::find_row(comm, rows, member, &row));
  PetscCall(option_table_detail::check_row(comm, *row, p));
  PetscFunctionReturn(0);
}

// Collective. The one row filling `member`, its given bounds supplied by the caller: for a
// bound known from outside P (2 d0 for the flume's depth, which FlumeParams does not hold).
template <class P, std::size_t N, class Member>
PetscErrorCode check_option(MPI_Comm comm, const OptionRow<P> (&rows)[N], Member P::*member, const P &p,
                            const BoundValues &given) {
  PetscFunctionBeginUser;
  const OptionRow<P> *row = nullptr;
  PetscCall(option_table_detail::find_row(comm, rows, member, &row));
  PetscCall(check_option(comm, row->key, static_cast<double>(p.*member), given));
  PetscFunctionReturn(0);
}

}  // namespace mpsflume
