#include "io/xdmf_writer.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <utility>

#include "io/output_fields.hpp"

namespace mpsflume {
namespace {

std::string xml_escape(const std::string &s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// XDMF names element types by NumberType plus Precision in bytes.
const char *xdmf_number_type(FieldType t) {
  switch (t) {
    case FieldType::kFloat64:
      return "Float";
    case FieldType::kInt32:  // the precision tells 4 from 8 bytes
    case FieldType::kInt64:
      return "Int";
    case FieldType::kUInt8:
      return "UChar";
  }
  return "";
}

// Two-component vectors are declared Vector with dimensions N 2: the legacy XDMF reader of
// VTK/ParaView pads them to three components, and the Xdmf3 readers load them as a
// two-component point array.
const char *xdmf_attribute_type(int components) {
  if (components == 1) return "Scalar";
  if (components <= 3) return "Vector";
  return "Matrix";
}

std::string data_item(const OutputField &f, const std::string &h5_file, std::int64_t n) {
  std::ostringstream s;
  s << "<DataItem Dimensions=\"" << n;
  if (f.components > 1) s << ' ' << f.components;
  s << "\" NumberType=\"" << xdmf_number_type(f.type) << "\" Precision=\"" << field_type_size(f.type)
    << "\" Format=\"HDF\">" << xml_escape(h5_file) << ":/particles/" << f.name << "</DataItem>";
  return s.str();
}

}  // namespace

XdmfWriter::XdmfWriter(std::string directory, std::string file_name)
    : directory_(std::move(directory)), file_name_(std::move(file_name)) {}

std::string XdmfWriter::path() const {
  if (directory_.empty()) return file_name_;
  if (directory_.back() == '/') return directory_ + file_name_;
  return directory_ + "/" + file_name_;
}

// Version 2 with a Polyvertex topology that has no connectivity: the XDMF 2 model defines
// implicit connectivity 0..N-1 for it, which the legacy reader turns into one vertex cell per
// particle, and the Xdmf3 readers still load every point with its attributes. Spelling out
// the connectivity would need an extra N-entry dataset in every output file.
std::string XdmfWriter::document() const {
  std::ostringstream s;
  s << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
    << "<Xdmf Version=\"2.0\">\n"
    << "  <Domain>\n"
    << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  char time[32];
  for (std::size_t k = 0; k < steps_.size(); ++k) {
    const Step &st = steps_[k];
    // 17 significant digits so that the time read back is the double that was written.
    std::snprintf(time, sizeof time, "%.17g", st.time);
    s << "      <Grid Name=\"output_" << k << "\" GridType=\"Uniform\">\n"
      << "        <Time Value=\"" << time << "\"/>\n"
      << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << st.n_global
      << "\" NodesPerElement=\"1\"/>\n";
    for (const OutputField &f : output_fields()) {
      if (f.role == FieldRole::kGeometry) {
        s << "        <Geometry GeometryType=\"" << (f.components == 2 ? "XY" : "XYZ") << "\">\n"
          << "          " << data_item(f, st.h5_file, st.n_global) << "\n"
          << "        </Geometry>\n";
      } else {
        s << "        <Attribute Name=\"" << f.name << "\" AttributeType=\"" << xdmf_attribute_type(f.components)
          << "\" Center=\"Node\">\n"
          << "          " << data_item(f, st.h5_file, st.n_global) << "\n"
          << "        </Attribute>\n";
      }
    }
    s << "      </Grid>\n";
  }
  s << "    </Grid>\n"
    << "  </Domain>\n"
    << "</Xdmf>\n";
  return s.str();
}

PetscErrorCode XdmfWriter::add(MPI_Comm comm, const std::string &h5_file_name_relative, double time,
                               std::int64_t n_global) {
  PetscFunctionBeginUser;
  // Every rank keeps the list, so any rank could take over writing and all agree on size().
  steps_.push_back(Step{h5_file_name_relative, time, n_global});

  int err = 0;
  PetscCall(write_document(comm, &err));
  if (err != 0) {
    steps_.pop_back();  // the document on disk does not list it, so neither do we
    SETERRQ(comm, PETSC_ERR_FILE_WRITE, "cannot write XDMF document %s: %s", path().c_str(), std::strerror(err));
  }
  PetscFunctionReturn(0);
}

PetscErrorCode XdmfWriter::write_document(MPI_Comm comm, int *err) const {
  PetscFunctionBeginUser;
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  *err = 0;
  if (rank == 0) {
    const std::string final_path = path();
    const std::string tmp = final_path + ".tmp";
    errno = 0;  // streams do not report why; errno from the failed system call is the best hint
    {
      std::ofstream out(tmp, std::ios::out | std::ios::trunc | std::ios::binary);
      if (out) {
        out << document();
        out.close();
      }
      if (!out) *err = errno ? errno : EIO;
    }
    if (*err == 0 && std::rename(tmp.c_str(), final_path.c_str()) != 0) *err = errno ? errno : EIO;
    if (*err != 0) (void)std::remove(tmp.c_str());
  }
  // Same code on every rank, so no rank carries on into a collective the others have left.
  PetscCallMPI(MPI_Bcast(err, 1, MPI_INT, 0, comm));
  PetscFunctionReturn(0);
}

PetscErrorCode XdmfWriter::restore(MPI_Comm comm, std::vector<Step> steps) {
  PetscFunctionBeginUser;
  steps_ = std::move(steps);
  int err = 0;
  PetscCall(write_document(comm, &err));
  PetscCheck(err == 0, comm, PETSC_ERR_FILE_WRITE, "cannot write XDMF document %s: %s", path().c_str(),
             std::strerror(err));
  PetscFunctionReturn(0);
}

}  // namespace mpsflume
