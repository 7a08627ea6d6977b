#include "core/error_report.hpp"

#include <yaml.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sstream>

namespace mpsflume {
namespace {

struct HandlerState {
  std::vector<CaseFile> case_files;
  bool printing = true;  // whether this rank reports the error now travelling up the stack
};

HandlerState &state() {
  static HandlerState s;
  return s;
}

// A value of "-0.5" is a value, not a key: keys start with a letter after the dash.
bool is_key(const std::string &token) {
  return token.size() > 1 && token[0] == '-' && std::isalpha(static_cast<unsigned char>(token[1]));
}

// Source paths as given to the compiler are long and differ between build trees.
const char *short_path(const char *file) {
  if (!file) return "?";
  const char *src = std::strstr(file, "/src/");
  if (src) return src + 1;
  if (std::strncmp(file, "./", 2) == 0) return file + 2;
  return file;
}

std::string keys_with_value(const std::string &value, const std::vector<std::pair<std::string, std::string>> &options) {
  std::string keys;
  for (const auto &[key, v] : options) {
    bool match = v == value;
    // Array options (-gauge_x 0.5,abc) are parsed one comma-separated entry at a time.
    std::stringstream entries(v);
    std::string entry;
    while (!match && std::getline(entries, entry, ',')) match = entry == value;
    if (!match) continue;
    if (!keys.empty()) keys += " or ";
    keys.append("-").append(key).append(" = ").append(v);
  }
  return keys;
}

// PETSc 3.18's rule (PetscOptionsFilename in options.c) for an -options_file: YAML when the
// name ends in ":yaml" (which is not part of the path), ".yaml", ".yml" or ".json", or when the
// file starts with "%YAML " or "---". Files it reads with its own parser never raise a YAML
// error, so they are not suspects.
bool read_as_yaml(const CaseFile &f, std::string *path) {
  *path = f.path;
  if (f.yaml) return true;
  auto ends_with = [](const std::string &s, const char *tail) {
    const std::size_t n = std::strlen(tail);
    return s.size() >= n && s.compare(s.size() - n, n, tail) == 0;
  };
  if (ends_with(*path, ":yaml")) {
    path->resize(path->size() - 5);
    return true;
  }
  if (ends_with(*path, ".yaml") || ends_with(*path, ".yml") || ends_with(*path, ".json")) return true;
  std::FILE *fh = std::fopen(path->c_str(), "r");
  if (!fh) return false;
  char head[6] = {};
  const std::size_t got = std::fread(head, 1, sizeof head, fh);
  std::fclose(fh);
  return (got == 6 && std::memcmp(head, "%YAML ", 6) == 0) || (got >= 3 && std::memcmp(head, "---", 3) == 0);
}

// Why PETSc's YAML reader cannot have taken the file at `path`; "" when libyaml loads it.
std::string yaml_file_problem(const std::string &path) {
  std::FILE *fh = std::fopen(path.c_str(), "r");
  if (!fh) return std::string("it cannot be opened: ") + std::strerror(errno);
  std::string text;
  char buf[4096];
  std::size_t got = 0;
  while ((got = std::fread(buf, 1, sizeof buf, fh)) > 0) text.append(buf, got);
  const bool read_failed = std::ferror(fh);
  const int read_errno = errno;
  std::fclose(fh);
  if (read_failed) return std::string("it cannot be read: ") + std::strerror(read_errno);
  // PETSc hands libyaml the file as a C string: a NUL ends it there.
  text.resize(std::strlen(text.c_str()));

  yaml_parser_t parser;
  if (!yaml_parser_initialize(&parser)) return "";
  yaml_parser_set_input_string(&parser, reinterpret_cast<const unsigned char *>(text.data()), text.size());
  std::string problem;
  // PETSc loads every document of the stream, so an error in a later one counts too.
  for (;;) {
    yaml_document_t doc;
    if (!yaml_parser_load(&parser, &doc)) {
      std::ostringstream why;
      why << "libyaml: line " << parser.problem_mark.line + 1 << ", column " << parser.problem_mark.column + 1 << ": "
          << (parser.problem ? parser.problem : "cannot load it");
      if (parser.context) why << " " << parser.context << " that starts at line " << parser.context_mark.line + 1;
      problem = why.str();
      break;
    }
    const bool end_of_stream = yaml_document_get_root_node(&doc) == nullptr;
    yaml_document_delete(&doc);
    if (end_of_stream) break;
  }
  yaml_parser_delete(&parser);
  return problem;
}

PetscErrorCode compact_handler(MPI_Comm comm, int line, const char *fun, const char *file, PetscErrorCode n,
                               PetscErrorType p, const char *mess, void *) {
  HandlerState &s = state();
  int mpi_up = 0, mpi_down = 0;
  MPI_Initialized(&mpi_up);
  MPI_Finalized(&mpi_down);
  const bool mpi = mpi_up && !mpi_down;
  int world_rank = 0, world_size = 1;
  if (mpi) {
    MPI_Comm_rank(MPI_COMM_WORLD, &world_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &world_size);
  }
  if (p == PETSC_ERROR_INITIAL) {
    std::string text = mess ? mess : "";
    // Options are the same on every rank, so an error about one is raised alike everywhere.
    std::string explained;
    if (mpi) {
      char *all = nullptr;
      if (PetscOptionsGetAll(nullptr, &all) == 0 && all) {
        explained = explain_option_type_error(text, split_options_text(all));
        (void)PetscFree(all);
      }
    }
    int comm_rank = 0, comm_size = 1;
    if (mpi && comm != MPI_COMM_NULL) {
      MPI_Comm_rank(comm, &comm_rank);
      MPI_Comm_size(comm, &comm_size);
    }
    const bool collective = comm_size > 1 || !explained.empty() || !mpi;
    // A collective error is raised alike on every rank of comm: rank 0 of it speaks for all.
    s.printing = collective ? (explained.empty() ? comm_rank == 0 : world_rank == 0) : true;
    if (!s.printing) return n;
    if (!explained.empty()) text = explained;
    if (fun && std::strstr(fun, "YAML")) text += case_file_note(s.case_files);
    const char *kind = nullptr;
    PetscErrorMessage(n, &kind, nullptr);
    char where[32] = "";
    if (!collective && world_size > 1) std::snprintf(where, sizeof where, "[rank %d] ", world_rank);
    std::fprintf(stderr, "%smpsflume error: %s\n", where, text.c_str());
    if (kind)
      std::fprintf(stderr, "%s  (%s, PETSc error code %d)\n", where, kind, static_cast<int>(n));
    else
      std::fprintf(stderr, "%s  (PETSc error code %d)\n", where, static_cast<int>(n));
    std::fprintf(stderr, "%s  at %s() %s:%d\n", where, fun ? fun : "?", short_path(file), line);
  } else if (s.printing) {
    char where[32] = "";
    if (world_size > 1 && world_rank != 0) std::snprintf(where, sizeof where, "[rank %d] ", world_rank);
    std::fprintf(stderr, "%s  from %s() %s:%d\n", where, fun ? fun : "?", short_path(file), line);
  }
  std::fflush(stderr);
  return n;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> split_options_text(const std::string &text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::stringstream in(text);
  std::string token;
  std::vector<std::string> tokens;
  while (in >> token) tokens.push_back(token);
  for (std::size_t k = 0; k < tokens.size(); ++k) {
    if (!is_key(tokens[k])) continue;
    std::string value;
    if (k + 1 < tokens.size() && !is_key(tokens[k + 1])) value = tokens[k + 1];
    out.emplace_back(tokens[k].substr(1), value);
  }
  return out;
}

std::string explain_option_type_error(const std::string &message,
                                      const std::vector<std::pair<std::string, std::string>> &options) {
  // PETSc 3.18's wording (src/sys/objects/options.c), value first, then what was expected.
  struct Pattern {
    const char *prefix, *suffix, *expected;
  };
  const Pattern patterns[] = {
      {"Input string ", " has no numeric value", "a real number (e.g. 0.01, 1e-3)"},
      {"Input string ", " has no integer value", "an integer (no decimal point or exponent)"},
      {"Unknown logical value: ", "", "true or false (also yes/no, 1/0)"},
  };
  for (const Pattern &pat : patterns) {
    const std::size_t lp = std::strlen(pat.prefix);
    if (message.compare(0, lp, pat.prefix) != 0) continue;
    std::size_t end = message.size();
    if (pat.suffix[0]) {
      end = message.find(pat.suffix, lp);
      if (end == std::string::npos) continue;
    }
    const std::string value = message.substr(lp, end - lp);
    const std::string keys = keys_with_value(value, options);
    if (keys.empty()) return "";
    return "Option " + keys + " has the wrong type: allowed " + pat.expected;
  }
  return "";
}

std::string case_file_note(const std::vector<CaseFile> &case_files) {
  static const char advice[] = "indentation, a ':' after each key, closed brackets and quotes";
  std::vector<std::string> suspects;
  for (const CaseFile &f : case_files) {
    std::string path;
    if (!read_as_yaml(f, &path)) continue;
    // PETSc reads the files in this order and stops at the first it cannot take.
    const std::string problem = yaml_file_problem(path);
    if (!problem.empty())
      return " (case file " + f.path + ": check that it exists, is readable and is valid YAML: " + advice + "; " +
             problem + ")";
    suspects.push_back(f.path);
  }
  if (suspects.empty()) return "";
  if (suspects.size() == 1)
    return " (case file " + suspects[0] + ": check that it exists, is readable and is valid YAML: " + advice + ")";
  std::string names;
  for (const std::string &name : suspects) names += (names.empty() ? "" : ", ") + name;
  return " (case files " + names + ": check that they exist, are readable and are valid YAML: " + advice + ")";
}

PetscErrorCode push_compact_error_handler(const std::vector<CaseFile> &case_files) {
  state().case_files = case_files;
  return PetscPushErrorHandler(compact_handler, nullptr);
}

}  // namespace mpsflume
