#include <gtest/gtest.h>
#include <hdf5.h>
#include <petscsys.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/particles.hpp"
#include "io/hdf5_particles.hpp"
#include "io/output_fields.hpp"
#include "io/xdmf_writer.hpp"

namespace {

using namespace mpsflume;

// Unique per process so that concurrent test runs (ctest -j, several build trees) never share
// files.
std::string temp_path(const std::string &tag) {
  return "/tmp/mpsflume_test_" + std::to_string(static_cast<long>(getpid())) + "_" + tag;
}

bool file_exists(const std::string &path) {
  return std::ifstream(path).good();
}

std::string read_text(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t count_of(const std::string &text, const std::string &needle) {
  std::size_t n = 0;
  for (std::size_t pos = text.find(needle); pos != std::string::npos; pos = text.find(needle, pos + 1)) ++n;
  return n;
}

template <typename T>
bool same_bits(T a, T b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// Values chosen so that any conversion, truncation or reordering would show: non-monotonic
// ids above 2^32, and doubles that only survive an exact bit copy.
Particles make_particles(std::size_t count) {
  Particles p;
  for (std::size_t i = 0; i < count; ++i) {
    const double t = static_cast<double>(i);
    const std::int64_t id = 5'000'000'000LL + static_cast<std::int64_t>((i * 7919) % count) * 3;
    p.push_back(0.001 * t + 1.0 / 3.0, -0.5 * t - 1e-17, std::sin(t), std::nextafter(t, -1.0),
                static_cast<std::int32_t>(i % kNumKinds), id);
    p.p[i] = 1000.0 * std::cos(t) + 1e5;
    p.n[i] = 6.0 + 1.0 / (t + 7.0);
    p.free_surface[i] = static_cast<std::uint8_t>(i % 3 == 0);
    p.permeable[i] = static_cast<std::uint8_t>(i % 5 == 1);
    p.row[i] = static_cast<PetscInt>(i);
  }
  if (count > 5) {
    p.x[0] = -0.0;
    p.y[1] = std::numeric_limits<double>::denorm_min();
    p.u[2] = std::numeric_limits<double>::max();
    p.v[3] = -std::numeric_limits<double>::infinity();
    std::uint64_t nan_bits = 0x7ff8000000001234ULL;  // quiet NaN with a payload
    std::memcpy(&p.p[4], &nan_bits, sizeof nan_bits);
    p.n[5] = std::numeric_limits<double>::lowest();
  }
  return p;
}

void expect_same_particles_by_id(const Particles &written, const Particles &read) {
  ASSERT_EQ(read.n_owned, written.n_owned);
  std::map<std::int64_t, std::size_t> index;
  for (std::size_t i = 0; i < written.n_owned; ++i) index[written.id[i]] = i;
  ASSERT_EQ(index.size(), written.n_owned) << "test data must have unique ids";
  for (std::size_t j = 0; j < read.n_owned; ++j) {
    const auto it = index.find(read.id[j]);
    ASSERT_NE(it, index.end()) << "unknown id " << read.id[j];
    const std::size_t i = it->second;
    EXPECT_TRUE(same_bits(written.x[i], read.x[j])) << "x of id " << read.id[j];
    EXPECT_TRUE(same_bits(written.y[i], read.y[j])) << "y of id " << read.id[j];
    EXPECT_TRUE(same_bits(written.u[i], read.u[j])) << "u of id " << read.id[j];
    EXPECT_TRUE(same_bits(written.v[i], read.v[j])) << "v of id " << read.id[j];
    EXPECT_TRUE(same_bits(written.p[i], read.p[j])) << "p of id " << read.id[j];
    EXPECT_TRUE(same_bits(written.n[i], read.n[j])) << "n of id " << read.id[j];
    EXPECT_EQ(written.kind[i], read.kind[j]) << "kind of id " << read.id[j];
    EXPECT_EQ(written.free_surface[i], read.free_surface[j]) << "free_surface of id " << read.id[j];
    EXPECT_EQ(written.permeable[i], read.permeable[j]) << "permeable of id " << read.id[j];
    index.erase(it);
  }
}

// Runs a call that must fail, without PETSc's traceback or HDF5's error stack on stderr.
template <typename F>
PetscErrorCode expect_quiet_failure(F &&call) {
  H5E_auto2_t old_func = nullptr;
  void *old_data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &old_func, &old_data);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
  const PetscErrorCode ierr = call();
  PetscPopErrorHandler();
  H5Eset_auto2(H5E_DEFAULT, old_func, old_data);
  return ierr;
}

// Reads a string attribute the way a Python user gets it from h5py as str: variable-length UTF-8.
std::string read_string_attribute(hid_t loc, const char *name) {
  const hid_t attr = H5Aopen(loc, name, H5P_DEFAULT);
  if (attr < 0) return "<missing>";
  const hid_t type = H5Aget_type(attr);
  std::string value = "<not a variable-length UTF-8 string>";
  if (H5Tget_class(type) == H5T_STRING && H5Tis_variable_str(type) > 0 && H5Tget_cset(type) == H5T_CSET_UTF8) {
    char *text = nullptr;
    if (H5Aread(attr, type, &text) >= 0 && text) value = text;
    H5free_memory(text);
  }
  H5Tclose(type);
  H5Aclose(attr);
  return value;
}

// Names of the opening tags in document order; empty if the tags do not nest properly.
std::vector<std::string> xml_open_tags_if_well_formed(const std::string &doc) {
  std::vector<std::string> stack, opened;
  std::size_t pos = 0;
  while ((pos = doc.find('<', pos)) != std::string::npos) {
    const std::size_t end = doc.find('>', pos);
    if (end == std::string::npos) return {};
    const std::string tag = doc.substr(pos + 1, end - pos - 1);
    pos = end + 1;
    if (tag.empty() || tag[0] == '?' || tag[0] == '!') continue;
    if (tag[0] == '/') {
      if (stack.empty() || stack.back() != tag.substr(1)) return {};
      stack.pop_back();
      continue;
    }
    const std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
    opened.push_back(name);
    if (tag.back() != '/') stack.push_back(name);
  }
  if (!stack.empty()) return {};
  return opened;
}

TEST(Hdf5Particles, RoundTripPreservesEveryFieldBitwiseById) {
  const std::string path = temp_path("roundtrip.h5");
  const Particles written = make_particles(317);
  ASSERT_EQ(write_particles_h5(PETSC_COMM_WORLD, path, written, 1.25, 42, 1e-4, "{}"), 0);

  Particles read;
  H5Header header;
  ASSERT_EQ(read_particles_h5(PETSC_COMM_WORLD, path, read, header), 0);
  EXPECT_EQ(header.n_global, 317);
  expect_same_particles_by_id(written, read);
  EXPECT_EQ(read.n_ghost, 0u);
  EXPECT_EQ(read.row.size(), read.n_owned);
  for (const PetscInt r : read.row) EXPECT_EQ(r, -1);
  std::remove(path.c_str());
}

TEST(Hdf5Particles, SuccessfulWriteLeavesNoTemporaryFile) {
  const std::string path = temp_path("notmp.h5");
  ASSERT_EQ(write_particles_h5(PETSC_COMM_WORLD, path, make_particles(10), 0.0, 0, 0.0, ""), 0);
  EXPECT_TRUE(file_exists(path));
  EXPECT_FALSE(file_exists(path + ".tmp"));
  std::remove(path.c_str());
}

TEST(Hdf5Particles, HeaderAttributesRoundTripExactly) {
  const std::string path = temp_path("header.h5");
  const std::string options = "{\"case\": \"flume\",\n \"nu\": 1e-6, \"name\": \"\xce\xbd <&>\"}";
  const double time = 12.345678901234567, dt = 1.0 / 3.0;
  const std::int64_t step = 9'876'543'210LL;
  ASSERT_EQ(write_particles_h5(PETSC_COMM_WORLD, path, make_particles(3), time, step, dt, options), 0);

  Particles read;
  H5Header header;
  ASSERT_EQ(read_particles_h5(PETSC_COMM_WORLD, path, read, header), 0);
  EXPECT_TRUE(same_bits(header.time, time));
  EXPECT_EQ(header.step, step);
  EXPECT_TRUE(same_bits(header.dt, dt));
  EXPECT_EQ(header.options, options);
  EXPECT_EQ(header.n_global, 3);
  std::remove(path.c_str());
}

TEST(Hdf5Particles, OptionsTextOver64KiBRoundTripsExactly) {
  const std::string path = temp_path("bigopts.h5");
  std::string options;
  for (int i = 0; options.size() < 200 * 1024; ++i) options += static_cast<char>(1 + i % 255);
  ASSERT_EQ(write_particles_h5(PETSC_COMM_WORLD, path, make_particles(4), 0.0, 0, 0.0, options), 0);
  Particles read;
  H5Header header;
  ASSERT_EQ(read_particles_h5(PETSC_COMM_WORLD, path, read, header), 0);
  EXPECT_EQ(header.options, options);
  std::remove(path.c_str());
}

// Checks the file against the published contract itself, not against output_fields(), so a
// change to the table that breaks users' scripts fails here.
TEST(Hdf5Particles, FileLayoutMatchesOutputContract) {
  const std::string path = temp_path("layout.h5");
  const std::size_t n = 25;
  ASSERT_EQ(write_particles_h5(PETSC_COMM_WORLD, path, make_particles(n), 2.0, 7, 0.01, "opts"), 0);

  struct Expected {
    const char *name;
    H5T_class_t cls;
    std::size_t bytes;
    H5T_sign_t sign;
    int components;
    const char *unit;
  };
  const Expected contract[] = {
      {"position", H5T_FLOAT, 8, H5T_SGN_ERROR, 2, "m"},
      {"velocity", H5T_FLOAT, 8, H5T_SGN_ERROR, 2, "m/s"},
      {"pressure", H5T_FLOAT, 8, H5T_SGN_ERROR, 1, "Pa"},
      {"number_density", H5T_FLOAT, 8, H5T_SGN_ERROR, 1, nullptr},
      {"kind", H5T_INTEGER, 4, H5T_SGN_2, 1, nullptr},
      {"free_surface", H5T_INTEGER, 1, H5T_SGN_NONE, 1, nullptr},
      {"permeable", H5T_INTEGER, 1, H5T_SGN_NONE, 1, nullptr},
      {"id", H5T_INTEGER, 8, H5T_SGN_2, 1, nullptr},
      {"owner_rank", H5T_INTEGER, 4, H5T_SGN_2, 1, nullptr},
  };
  EXPECT_EQ(output_fields().size(), sizeof contract / sizeof contract[0]);

  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const hid_t root = H5Gopen2(file, "/", H5P_DEFAULT);
  struct RootAttr {
    const char *name;
    H5T_class_t cls;
    std::size_t bytes;
  };
  for (const RootAttr &a :
       {RootAttr{"time", H5T_FLOAT, 8}, RootAttr{"step", H5T_INTEGER, 8}, RootAttr{"dt", H5T_FLOAT, 8}}) {
    const hid_t attr = H5Aopen(root, a.name, H5P_DEFAULT);
    ASSERT_GE(attr, 0) << a.name;
    const hid_t type = H5Aget_type(attr);
    EXPECT_EQ(H5Tget_class(type), a.cls) << a.name;
    EXPECT_EQ(H5Tget_size(type), a.bytes) << a.name;
    H5Tclose(type);
    H5Aclose(attr);
  }
  EXPECT_EQ(read_string_attribute(root, "options"), "opts");

  for (const Expected &e : contract) {
    const std::string dname = std::string("/particles/") + e.name;
    const hid_t dset = H5Dopen2(file, dname.c_str(), H5P_DEFAULT);
    ASSERT_GE(dset, 0) << dname;
    const hid_t type = H5Dget_type(dset);
    EXPECT_EQ(H5Tget_class(type), e.cls) << dname;
    EXPECT_EQ(H5Tget_size(type), e.bytes) << dname;
    if (e.cls == H5T_INTEGER) {
      EXPECT_EQ(H5Tget_sign(type), e.sign) << dname;
    }
    const hid_t space = H5Dget_space(dset);
    hsize_t dims[3] = {0, 0, 0};
    const int ndims = H5Sget_simple_extent_dims(space, dims, nullptr);
    EXPECT_EQ(ndims, e.components > 1 ? 2 : 1) << dname;
    EXPECT_EQ(dims[0], n) << dname;
    if (e.components > 1) {
      EXPECT_EQ(dims[1], static_cast<hsize_t>(e.components)) << dname;
    }
    const std::string unit = read_string_attribute(dset, "unit");
    if (e.unit) {
      EXPECT_EQ(unit, e.unit) << dname;
    }
    EXPECT_NE(unit, "<missing>") << dname;
    const std::string description = read_string_attribute(dset, "description");
    EXPECT_NE(description, "<missing>") << dname;
    EXPECT_FALSE(description.empty()) << dname;
    H5Sclose(space);
    H5Tclose(type);
    H5Dclose(dset);
  }
  H5Gclose(root);
  H5Fclose(file);
  std::remove(path.c_str());
}

// Other tools (and h5py given numpy bytes) write fixed-length strings; restart must still read
// them.
TEST(Hdf5Particles, ReadAcceptsFixedLengthStringOptions) {
  const std::string path = temp_path("fixedopts.h5");
  ASSERT_EQ(write_particles_h5(PETSC_COMM_WORLD, path, make_particles(4), 0.0, 0, 0.0, "vl"), 0);
  {
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    ASSERT_GE(H5Adelete(file, "options"), 0);
    const std::string text = "fixed length";
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, text.size());  // no terminator stored, as numpy writes it
    H5Tset_strpad(type, H5T_STR_NULLPAD);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attr = H5Acreate2(file, "options", type, space, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(attr, 0);
    ASSERT_GE(H5Awrite(attr, type, text.data()), 0);
    H5Aclose(attr);
    H5Sclose(space);
    H5Tclose(type);
    H5Fclose(file);
  }
  Particles read;
  H5Header header;
  ASSERT_EQ(read_particles_h5(PETSC_COMM_WORLD, path, read, header), 0);
  EXPECT_EQ(header.options, "fixed length");
  std::remove(path.c_str());
}

TEST(Hdf5Particles, ZeroParticleWriteGivesReadableEmptyFile) {
  const std::string path = temp_path("empty.h5");
  const Particles none;
  ASSERT_EQ(write_particles_h5(PETSC_COMM_WORLD, path, none, 3.5, 11, 0.002, "empty"), 0);

  Particles read = make_particles(8);  // stale contents that the read must drop
  H5Header header;
  ASSERT_EQ(read_particles_h5(PETSC_COMM_WORLD, path, read, header), 0);
  EXPECT_EQ(header.n_global, 0);
  EXPECT_EQ(header.step, 11);
  EXPECT_EQ(header.options, "empty");
  EXPECT_EQ(read.n_owned, 0u);
  EXPECT_EQ(read.size(), 0u);
  EXPECT_TRUE(read.x.empty());
  EXPECT_TRUE(read.id.empty());
  std::remove(path.c_str());
}

TEST(Hdf5Particles, ReadDropsGhostsAndStaleEntries) {
  const std::string path = temp_path("ghosts.h5");
  const Particles written = make_particles(20);
  ASSERT_EQ(write_particles_h5(PETSC_COMM_WORLD, path, written, 0.0, 0, 0.0, ""), 0);

  Particles read = make_particles(50);
  read.resize(60);
  read.n_ghost = 10;
  H5Header header;
  ASSERT_EQ(read_particles_h5(PETSC_COMM_WORLD, path, read, header), 0);
  EXPECT_EQ(read.n_owned, 20u);
  EXPECT_EQ(read.n_ghost, 0u);
  for (std::size_t s :
       {read.x.size(), read.y.size(), read.u.size(), read.v.size(), read.p.size(), read.kind.size(), read.id.size(),
        read.n.size(), read.free_surface.size(), read.permeable.size(), read.row.size()})
    EXPECT_EQ(s, 20u);
  for (const PetscInt r : read.row) EXPECT_EQ(r, -1);
  expect_same_particles_by_id(written, read);
  std::remove(path.c_str());
}

TEST(Hdf5Particles, RewriteReplacesEarlierFileUnderSameName) {
  const std::string path = temp_path("rewrite.h5");
  ASSERT_EQ(write_particles_h5(PETSC_COMM_WORLD, path, make_particles(30), 1.0, 1, 0.1, "first"), 0);
  const Particles second = make_particles(12);
  ASSERT_EQ(write_particles_h5(PETSC_COMM_WORLD, path, second, 2.0, 2, 0.1, "second"), 0);
  Particles read;
  H5Header header;
  ASSERT_EQ(read_particles_h5(PETSC_COMM_WORLD, path, read, header), 0);
  EXPECT_EQ(header.options, "second");
  EXPECT_EQ(header.step, 2);
  expect_same_particles_by_id(second, read);
  std::remove(path.c_str());
}

TEST(Hdf5Particles, WriteIntoMissingDirectoryReturnsErrorAndCreatesNothing) {
  const std::string dir = temp_path("no_such_dir");
  const std::string path = dir + "/out.h5";
  const Particles p = make_particles(5);
  const PetscErrorCode ierr =
      expect_quiet_failure([&] { return write_particles_h5(PETSC_COMM_WORLD, path, p, 0.0, 0, 0.0, ""); });
  EXPECT_NE(ierr, 0);
  EXPECT_FALSE(file_exists(path));
  EXPECT_FALSE(file_exists(path + ".tmp"));
}

TEST(Hdf5Particles, ReadOfMissingFileReturnsErrorAndKeepsParticles) {
  Particles p = make_particles(6);
  H5Header header;
  const std::string path = temp_path("never_written.h5");
  const PetscErrorCode ierr =
      expect_quiet_failure([&] { return read_particles_h5(PETSC_COMM_WORLD, path, p, header); });
  EXPECT_NE(ierr, 0);
  EXPECT_EQ(p.n_owned, 6u);
}

TEST(XdmfWriter, DocumentListsEveryAddedOutputAsUniformGrid) {
  const std::string dir = "/tmp";
  const std::string name = "mpsflume_test_" + std::to_string(static_cast<long>(getpid())) + ".xmf";
  XdmfWriter xdmf(dir, name);
  const std::vector<std::string> files = {"particles_000000.h5", "particles_000010.h5", "particles_000020.h5"};
  const double times[] = {0.0, 0.25, 0.1 + 0.2};
  const std::int64_t counts[] = {317, 318, 0};
  for (int k = 0; k < 3; ++k) ASSERT_EQ(xdmf.add(PETSC_COMM_WORLD, files[k], times[k], counts[k]), 0);
  EXPECT_EQ(xdmf.size(), 3u);
  ASSERT_EQ(xdmf.path(), dir + "/" + name);

  const std::string doc = read_text(xdmf.path());
  EXPECT_FALSE(file_exists(xdmf.path() + ".tmp"));
  const std::vector<std::string> tags = xml_open_tags_if_well_formed(doc);
  ASSERT_FALSE(tags.empty()) << "not well-formed:\n" << doc;
  EXPECT_EQ(tags.front(), "Xdmf");
  EXPECT_EQ(count_of(doc, "<Grid "), 4u);
  EXPECT_EQ(count_of(doc, "CollectionType=\"Temporal\""), 1u);
  EXPECT_EQ(count_of(doc, "GridType=\"Uniform\""), 3u);
  EXPECT_EQ(count_of(doc, "<Time "), 3u);
  EXPECT_EQ(count_of(doc, "TopologyType=\"Polyvertex\""), 3u);
  EXPECT_EQ(count_of(doc, "GeometryType=\"XY\""), 3u);
  // Each grid references every field of the table, in its own file.
  for (const std::string &f : files) EXPECT_EQ(count_of(doc, ">" + f + ":/particles/"), output_fields().size()) << f;
  for (const OutputField &f : output_fields())
    EXPECT_EQ(count_of(doc, ":/particles/" + std::string(f.name) + "<"), 3u) << f.name;
  EXPECT_NE(doc.find("<Time Value=\"0.25\"/>"), std::string::npos);
  EXPECT_NE(doc.find("<Time Value=\"0.30000000000000004\"/>"), std::string::npos);
  EXPECT_NE(doc.find("Dimensions=\"318 2\""), std::string::npos);
  EXPECT_NE(doc.find("Name=\"velocity\" AttributeType=\"Vector\""), std::string::npos);
  EXPECT_NE(doc.find("Name=\"pressure\" AttributeType=\"Scalar\""), std::string::npos);
  EXPECT_NE(doc.find("Dimensions=\"317\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">"
                     "particles_000000.h5:/particles/id<"),
            std::string::npos);
  EXPECT_NE(doc.find("NumberType=\"UChar\" Precision=\"1\" Format=\"HDF\">"
                     "particles_000000.h5:/particles/free_surface<"),
            std::string::npos);
  EXPECT_NE(doc.find("Name=\"owner_rank\" AttributeType=\"Scalar\""), std::string::npos);
  std::remove(xdmf.path().c_str());
}

TEST(XdmfWriter, AddIntoMissingDirectoryReturnsErrorAndForgetsTheStep) {
  XdmfWriter xdmf(temp_path("no_such_xdmf_dir"), "particles.xmf");
  const PetscErrorCode ierr = expect_quiet_failure([&] { return xdmf.add(PETSC_COMM_WORLD, "a.h5", 0.0, 1); });
  EXPECT_NE(ierr, 0);
  EXPECT_EQ(xdmf.size(), 0u);
  EXPECT_FALSE(file_exists(xdmf.path()));
}

// owner_rank is the writer's rank on every row (0 here: the unit tests run on one rank), and
// it is derived, not state: a file without it (written before it existed) still reads back.
TEST(Hdf5Particles, OwnerRankIsTheWritersRankAndOptionalOnRead) {
  const std::string path = temp_path("owner.h5");
  const std::size_t n = 13;
  const Particles written = make_particles(n);
  ASSERT_EQ(write_particles_h5(PETSC_COMM_WORLD, path, written, 1.0, 3, 0.01, "opts"), 0);
  {
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    const hid_t dset = H5Dopen2(file, "/particles/owner_rank", H5P_DEFAULT);
    ASSERT_GE(dset, 0);
    std::vector<std::int32_t> owner(n, -1);
    ASSERT_GE(H5Dread(dset, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, owner.data()), 0);
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(owner[i], 0) << i;
    H5Dclose(dset);
    ASSERT_GE(H5Ldelete(file, "/particles/owner_rank", H5P_DEFAULT), 0);
    H5Fclose(file);
  }
  Particles read;
  H5Header header;
  ASSERT_EQ(read_particles_h5(PETSC_COMM_WORLD, path, read, header), 0);
  ASSERT_EQ(read.n_owned, n);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(read.id[i], written.id[i]);
    EXPECT_TRUE(same_bits(read.x[i], written.x[i]));
  }
  std::remove(path.c_str());
}

}  // namespace
