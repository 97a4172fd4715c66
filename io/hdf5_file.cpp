// The HDF5 wrapper (see hdf5_file.hpp). Every call into HDF5 runs inside guard(), which turns the library's
// H5::Exception into Hdf5Error naming the file and object. Files use the default (1.8-compatible) format
// on purpose: the latest format marks a file "open for writing" in its superblock, and a writer that dies
// before closing would leave a file that h5py refuses to open without h5clear.
#include "io/hdf5_file.hpp"

#include "io/detail/hdf5_checked_read.hpp"

#include <H5Cpp.h>

#include <algorithm>
#include <map>
#include <utility>

namespace icetank {

Hdf5Error::Hdf5Error(const std::string& file, const std::string& object, const std::string& problem)
    : std::runtime_error("HDF5 file '" + file + "', object '" + object + "': " + problem) {}

struct Hdf5File::Impl {
  H5::H5File file;
  bool open = false;
  std::uint64_t file_bytes = 0;   // of the file when opened for reading: no dataset can hold more
  std::map<std::string, H5::DataSet> appendables;   // kept open: re-opening per append costs more than the write
};

namespace {

const H5::PredType& memoryType(Hdf5Scalar t) {
  switch (t) {
    case Hdf5Scalar::F64: return H5::PredType::NATIVE_DOUBLE;
    case Hdf5Scalar::I64: return H5::PredType::NATIVE_INT64;
    case Hdf5Scalar::U64: return H5::PredType::NATIVE_UINT64;
    case Hdf5Scalar::I32: return H5::PredType::NATIVE_INT32;
    case Hdf5Scalar::U32: return H5::PredType::NATIVE_UINT32;
    case Hdf5Scalar::U16: return H5::PredType::NATIVE_UINT16;
    case Hdf5Scalar::U8: return H5::PredType::NATIVE_UINT8;
  }
  return H5::PredType::NATIVE_DOUBLE;
}

// Little-endian standard types in the file, so a file written here reads the same anywhere.
const H5::PredType& fileType(Hdf5Scalar t) {
  switch (t) {
    case Hdf5Scalar::F64: return H5::PredType::IEEE_F64LE;
    case Hdf5Scalar::I64: return H5::PredType::STD_I64LE;
    case Hdf5Scalar::U64: return H5::PredType::STD_U64LE;
    case Hdf5Scalar::I32: return H5::PredType::STD_I32LE;
    case Hdf5Scalar::U32: return H5::PredType::STD_U32LE;
    case Hdf5Scalar::U16: return H5::PredType::STD_U16LE;
    case Hdf5Scalar::U8: return H5::PredType::STD_U8LE;
  }
  return H5::PredType::IEEE_F64LE;
}

std::size_t elementBytes(Hdf5Scalar t) {
  switch (t) {
    case Hdf5Scalar::F64: case Hdf5Scalar::I64: case Hdf5Scalar::U64: return 8;
    case Hdf5Scalar::I32: case Hdf5Scalar::U32: return 4;
    case Hdf5Scalar::U16: return 2;
    case Hdf5Scalar::U8: return 1;
  }
  return 8;
}

std::string parentOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos || slash == 0) return "/";
  return path.substr(0, slash);
}

std::vector<std::string> components(const std::string& path) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : path) {
    if (c == '/') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

H5::StrType utf8StringType() {
  H5::StrType st(H5::PredType::C_S1, H5T_VARIABLE);
  st.setCset(H5T_CSET_UTF8);
  return st;
}

}  // namespace

// Runs f(), turning HDF5's exceptions into Hdf5Error about `object` in file `file`.
template <class F>
static auto guard(const std::string& file, const std::string& object, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const H5::Exception& e) {
    throw Hdf5Error(file, object, e.getFuncName() + ": " + e.getDetailMsg());
  }
}

Hdf5File::Hdf5File(const std::string& path, Mode mode) : impl_(std::make_unique<Impl>()), path_(path) {
  H5::Exception::dontPrint();   // errors reach the user once, as Hdf5Error, not as HDF5's stack dump
  guard(path_, "/", [&] {
    H5::FileAccPropList fapl;
    // A file being written takes no lock (HDF5 1.10 locks it exclusively by default), so that a reader
    // (h5py, `icetank view`) can open it while the run goes on (docs/output.md "Reading a running result").
    if (mode != Mode::ReadOnly && H5Pset_file_locking(fapl.getId(), false, true) < 0)
      throw Hdf5Error(path_, "/", "HDF5 refused to disable file locking");
    const unsigned flags = mode == Mode::Create ? H5F_ACC_TRUNC : mode == Mode::ReadWrite ? H5F_ACC_RDWR : H5F_ACC_RDONLY;
    impl_->file = H5::H5File(path_, flags, H5::FileCreatPropList::DEFAULT, fapl);
    impl_->open = true;
    // A file being written holds what this process wrote; only a file opened for reading is distrusted.
    impl_->file_bytes = mode == Mode::ReadOnly ? impl_->file.getFileSize() : ~std::uint64_t{0};
  });
}

Hdf5File::Hdf5File(const std::string& name, const void* image, std::size_t size)
    : impl_(std::make_unique<Impl>()), path_(name) {
  H5::Exception::dontPrint();
  guard(path_, "/", [&] {
    H5::FileAccPropList fapl;
    fapl.setCore(64 * 1024, false);   // in memory only: no backing file is written at close
    // HDF5 copies the image (the buffer is not ours to keep) and opens it instead of a file named `name`.
    if (H5Pset_file_image(fapl.getId(), const_cast<void*>(image), size) < 0)
      throw Hdf5Error(path_, "/", "HDF5 refused a file image of " + std::to_string(size) + " bytes");
    impl_->file = H5::H5File(path_, H5F_ACC_RDONLY, H5::FileCreatPropList::DEFAULT, fapl);
    impl_->open = true;
    impl_->file_bytes = impl_->file.getFileSize();
  });
}

Hdf5File::~Hdf5File() {
  try {
    close();
  } catch (...) {
    // A destructor must not throw; the data flushed so far is on disk.
  }
}

Hdf5File::Hdf5File(Hdf5File&&) noexcept = default;
Hdf5File& Hdf5File::operator=(Hdf5File&& o) noexcept {
  if (this != &o) {
    try { close(); } catch (...) {}
    impl_ = std::move(o.impl_);
    path_ = std::move(o.path_);
  }
  return *this;
}

bool Hdf5File::isOpen() const { return impl_ && impl_->open; }

void Hdf5File::flush() {
  if (!isOpen()) return;
  guard(path_, "/", [&] { impl_->file.flush(H5F_SCOPE_GLOBAL); });
}

void Hdf5File::close() {
  if (!isOpen()) return;
  impl_->open = false;
  impl_->appendables.clear();   // dataset handles first, else the file stays open behind our back
  guard(path_, "/", [&] { impl_->file.close(); });
}

void Hdf5File::createGroup(const std::string& group_path) {
  guard(path_, group_path, [&] {
    std::string cur;
    for (const std::string& c : components(group_path)) {
      cur += "/" + c;
      if (!impl_->file.nameExists(cur)) impl_->file.createGroup(cur);
    }
  });
}

bool Hdf5File::exists(const std::string& object_path) const {
  return guard(path_, object_path, [&] {
    std::string cur;
    for (const std::string& c : components(object_path)) {
      cur += "/" + c;
      if (!impl_->file.nameExists(cur)) return false;
    }
    return true;
  });
}

std::vector<std::string> Hdf5File::listGroup(const std::string& group_path) const {
  return guard(path_, group_path, [&] {
    H5::Group g = impl_->file.openGroup(group_path);
    std::vector<std::string> names;
    const hsize_t n = g.getNumObjs();
    for (hsize_t i = 0; i < n; ++i) names.push_back(g.getObjnameByIdx(i));
    std::sort(names.begin(), names.end());
    return names;
  });
}

namespace {
// Calls f(H5Object&) on the group or dataset at `path`.
template <class F>
auto withObject(const H5::H5File& file, const std::string& path, F&& f) -> decltype(f(std::declval<H5::Group&>())) {
  if (path == "/" || path.empty()) {
    H5::Group g = file.openGroup("/");
    return f(g);
  }
  if (file.childObjType(path) == H5O_TYPE_DATASET) {
    H5::DataSet d = file.openDataSet(path);
    return f(d);
  }
  H5::Group g = file.openGroup(path);
  return f(g);
}
}  // namespace

void Hdf5File::setAttribute(const std::string& object_path, const std::string& name, const std::string& value) {
  guard(path_, object_path + "@" + name, [&] {
    withObject(impl_->file, object_path, [&](H5::H5Object& o) {
      if (o.attrExists(name)) o.removeAttr(name);
      const H5::StrType st = utf8StringType();
      H5::Attribute a = o.createAttribute(name, st, H5::DataSpace(H5S_SCALAR));
      a.write(st, value);
    });
  });
}

void Hdf5File::setAttribute(const std::string& object_path, const std::string& name, double value) {
  guard(path_, object_path + "@" + name, [&] {
    withObject(impl_->file, object_path, [&](H5::H5Object& o) {
      if (o.attrExists(name)) o.removeAttr(name);
      H5::Attribute a = o.createAttribute(name, H5::PredType::IEEE_F64LE, H5::DataSpace(H5S_SCALAR));
      a.write(H5::PredType::NATIVE_DOUBLE, &value);
    });
  });
}

void Hdf5File::setAttribute(const std::string& object_path, const std::string& name, std::int64_t value) {
  guard(path_, object_path + "@" + name, [&] {
    withObject(impl_->file, object_path, [&](H5::H5Object& o) {
      if (o.attrExists(name)) o.removeAttr(name);
      H5::Attribute a = o.createAttribute(name, H5::PredType::STD_I64LE, H5::DataSpace(H5S_SCALAR));
      a.write(H5::PredType::NATIVE_INT64, &value);
    });
  });
}

bool Hdf5File::hasAttribute(const std::string& object_path, const std::string& name) const {
  return guard(path_, object_path + "@" + name,
               [&] { return withObject(impl_->file, object_path, [&](H5::H5Object& o) { return o.attrExists(name); }); });
}

std::string Hdf5File::stringAttribute(const std::string& object_path, const std::string& name) const {
  return guard(path_, object_path + "@" + name, [&] {
    return withObject(impl_->file, object_path, [&](H5::H5Object& o) {
      return detail::readStringAttribute(o.openAttribute(name), impl_->file_bytes, path_, object_path + "@" + name);
    });
  });
}

double Hdf5File::doubleAttribute(const std::string& object_path, const std::string& name) const {
  return guard(path_, object_path + "@" + name, [&] {
    return withObject(impl_->file, object_path, [&](H5::H5Object& o) {
      return detail::readDoubleAttribute(o.openAttribute(name), path_, object_path + "@" + name);
    });
  });
}

std::int64_t Hdf5File::intAttribute(const std::string& object_path, const std::string& name) const {
  return guard(path_, object_path + "@" + name, [&] {
    return withObject(impl_->file, object_path, [&](H5::H5Object& o) {
      return detail::readIntAttribute(o.openAttribute(name), path_, object_path + "@" + name);
    });
  });
}

void Hdf5File::writeRaw(const std::string& path, Hdf5Scalar type, const void* data, std::uint64_t rows,
                        std::uint64_t cols, int deflate_level) {
  createGroup(parentOf(path));
  guard(path_, path, [&] {
    const int rank = cols == 1 ? 1 : 2;
    const hsize_t dims[2] = {rows, cols};
    H5::DataSpace space(rank, dims);
    H5::DSetCreatPropList plist;
    if (rows > 0) {
      // Chunks of about 512 KiB: large enough for deflate, small enough to read a slice cheaply.
      const hsize_t chunk_rows = std::max<hsize_t>(1, std::min<hsize_t>(rows, (512 * 1024) / (elementBytes(type) * cols)));
      const hsize_t chunk[2] = {chunk_rows, cols};
      plist.setChunk(rank, chunk);
      if (deflate_level > 0) plist.setDeflate(deflate_level);
    }
    H5::DataSet d = impl_->file.createDataSet(path, fileType(type), space, plist);
    if (rows > 0) d.write(data, memoryType(type));
  });
}

void Hdf5File::createAppendableRaw(const std::string& path, Hdf5Scalar type, std::uint64_t cols,
                                   std::uint64_t chunk_rows, int deflate_level) {
  createGroup(parentOf(path));
  guard(path_, path, [&] {
    const int rank = cols == 1 ? 1 : 2;
    const hsize_t dims[2] = {0, cols};
    const hsize_t maxdims[2] = {H5S_UNLIMITED, cols};
    H5::DataSpace space(rank, dims, maxdims);
    H5::DSetCreatPropList plist;
    const hsize_t chunk[2] = {std::max<std::uint64_t>(1, chunk_rows), cols};
    plist.setChunk(rank, chunk);
    if (deflate_level > 0) plist.setDeflate(deflate_level);
    impl_->appendables[path] = impl_->file.createDataSet(path, fileType(type), space, plist);
  });
}

void Hdf5File::appendRaw(const std::string& path, Hdf5Scalar type, const void* data, std::uint64_t rows) {
  if (rows == 0) return;
  guard(path_, path, [&] {
    auto it = impl_->appendables.find(path);
    if (it == impl_->appendables.end()) it = impl_->appendables.emplace(path, impl_->file.openDataSet(path)).first;
    H5::DataSet& d = it->second;
    H5::DataSpace old_space = d.getSpace();
    const int rank = old_space.getSimpleExtentNdims();
    hsize_t dims[2] = {0, 1};
    old_space.getSimpleExtentDims(dims);
    const hsize_t old_rows = dims[0];
    hsize_t new_dims[2] = {old_rows + rows, dims[1]};
    d.extend(new_dims);
    H5::DataSpace file_space = d.getSpace();
    const hsize_t start[2] = {old_rows, 0};
    const hsize_t count[2] = {rows, dims[1]};
    file_space.selectHyperslab(H5S_SELECT_SET, count, start);
    H5::DataSpace mem_space(rank, count);
    d.write(data, memoryType(type), mem_space, file_space);
  });
}

void Hdf5File::truncateRows(const std::string& path, std::uint64_t rows) {
  guard(path_, path, [&] {
    auto it = impl_->appendables.find(path);
    if (it == impl_->appendables.end()) it = impl_->appendables.emplace(path, impl_->file.openDataSet(path)).first;
    H5::DataSet& d = it->second;
    hsize_t dims[2] = {0, 1};
    d.getSpace().getSimpleExtentDims(dims);
    if (rows > dims[0])
      throw Hdf5Error(path_, path, "has " + std::to_string(dims[0]) + " rows, fewer than the " + std::to_string(rows) +
                                       " to keep");
    dims[0] = rows;
    d.extend(dims);   // H5Dset_extent: shrinking drops the rows beyond
  });
}

void Hdf5File::remove(const std::string& object_path) {
  guard(path_, object_path, [&] {
    impl_->appendables.erase(object_path);
    impl_->file.unlink(object_path);
  });
}

bool Hdf5File::isDataset(const std::string& object_path) const {
  return exists(object_path) && object_path != "/" &&
         guard(path_, object_path, [&] { return impl_->file.childObjType(object_path) == H5O_TYPE_DATASET; });
}

std::vector<std::string> Hdf5File::attributeNames(const std::string& object_path) const {
  return guard(path_, object_path, [&] {
    return withObject(impl_->file, object_path, [&](H5::H5Object& o) {
      std::vector<std::string> names;
      const int n = o.getNumAttrs();
      for (int i = 0; i < n; ++i) names.push_back(o.openAttribute(static_cast<unsigned>(i)).getName());
      return names;
    });
  });
}

bool Hdf5File::isDoubleAttribute(const std::string& object_path, const std::string& name) const {
  return guard(path_, object_path + "@" + name, [&] {
    return withObject(impl_->file, object_path, [&](H5::H5Object& o) {
      const H5::Attribute a = o.openAttribute(name);
      return a.getTypeClass() == H5T_FLOAT && a.getSpace().getSimpleExtentNpoints() == 1;
    });
  });
}

bool Hdf5File::isFloatDataset(const std::string& path) const {
  return guard(path_, path, [&] { return impl_->file.openDataSet(path).getTypeClass() == H5T_FLOAT; });
}

void Hdf5File::overwriteDataset(const std::string& path, const std::vector<double>& values) {
  guard(path_, path, [&] {
    H5::DataSet d = impl_->file.openDataSet(path);
    const auto n = static_cast<std::uint64_t>(d.getSpace().getSimpleExtentNpoints());
    if (n != values.size())
      throw Hdf5Error(path_, path, "holds " + std::to_string(n) + " values, not the " + std::to_string(values.size()) +
                                       " given to overwrite it with");
    if (n > 0) d.write(values.data(), H5::PredType::NATIVE_DOUBLE);
  });
}

std::vector<std::uint64_t> Hdf5File::shape(const std::string& path) const {
  return guard(path_, path, [&] {
    H5::DataSet d = impl_->file.openDataSet(path);
    H5::DataSpace s = d.getSpace();
    const int rank = s.getSimpleExtentNdims();
    std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
    if (rank > 0) s.getSimpleExtentDims(dims.data());
    return std::vector<std::uint64_t>(dims.begin(), dims.end());
  });
}

void Hdf5File::readRaw(const std::string& path, Hdf5Scalar type, const std::function<void*(std::uint64_t)>& allocate,
                       std::vector<std::uint64_t>* shape_out, StringAttribute* attribute) const {
  guard(path_, path, [&] {
    const H5::DataSet d = impl_->file.openDataSet(path);
    const detail::CheckedExtent e = detail::checkedExtent(d, impl_->file_bytes, path_, path);
    void* data = allocate(e.element_count);
    if (e.element_count > 0) d.read(data, memoryType(type));
    if (shape_out) *shape_out = e.dims;
    if (attribute) {
      const std::string object = path + "@" + attribute->name;
      attribute->value = guard(path_, object, [&] {
        return d.attrExists(attribute->name)
                   ? detail::readStringAttribute(d.openAttribute(attribute->name), impl_->file_bytes, path_, object)
                   : std::string();
      });
    }
  });
}

}  // namespace icetank
