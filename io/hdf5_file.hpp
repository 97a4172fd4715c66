#pragma once
// The one thin wrapper over the HDF5 C++ API (shared/STYLE.md rule 8: each third-party C API is wrapped
// once). Nobody else includes H5Cpp.h: this header hides it behind a pimpl, every HDF5 error becomes a typed
// Hdf5Error that names the file and the object, and the file is closed by RAII (close() is idempotent and
// called from the destructor, so a run that stops early still leaves a readable file; see io/result_writer).
//
// Datasets are row-major arrays of rows x cols (cols = 1 gives a 1-D dataset). Element types are mapped
// from C++ types by Hdf5Scalar; strings are variable-length UTF-8 attributes.
//
// Reading trusts nothing in the file (issue 15): a dataset is read only after its type, rank, dimensions,
// filters and stored bytes are checked (io/detail/hdf5_checked_read.hpp), so a corrupted size is refused with
// an Hdf5Error before anything is allocated; attributes are checked for their type and element count.
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace icetank {

// Any failure inside HDF5: what() names the file, the object path and HDF5's own message.
class Hdf5Error : public std::runtime_error {
 public:
  Hdf5Error(const std::string& file, const std::string& object, const std::string& problem);
};

// Element types a dataset may hold.
enum class Hdf5Scalar : std::uint8_t { F64, I64, U64, I32, U32, U16, U8 };

template <class T> struct Hdf5ScalarOf;
template <> struct Hdf5ScalarOf<double> { static constexpr Hdf5Scalar value = Hdf5Scalar::F64; };
template <> struct Hdf5ScalarOf<std::int64_t> { static constexpr Hdf5Scalar value = Hdf5Scalar::I64; };
template <> struct Hdf5ScalarOf<std::uint64_t> { static constexpr Hdf5Scalar value = Hdf5Scalar::U64; };
template <> struct Hdf5ScalarOf<std::int32_t> { static constexpr Hdf5Scalar value = Hdf5Scalar::I32; };
template <> struct Hdf5ScalarOf<std::uint32_t> { static constexpr Hdf5Scalar value = Hdf5Scalar::U32; };
template <> struct Hdf5ScalarOf<std::uint16_t> { static constexpr Hdf5Scalar value = Hdf5Scalar::U16; };
template <> struct Hdf5ScalarOf<std::uint8_t> { static constexpr Hdf5Scalar value = Hdf5Scalar::U8; };

class Hdf5File {
 public:
  // Create truncates an existing file; ReadWrite opens one for reading and writing (a restarted run,
  // `icetank scale`).
  enum class Mode { Create, ReadOnly, ReadWrite };
  Hdf5File(const std::string& path, Mode mode);
  // Opens the bytes of a whole file held in memory, read-only (HDF5's core driver; nothing touches the disk).
  // `name` stands for the file in error messages.
  Hdf5File(const std::string& name, const void* image, std::size_t size);
  ~Hdf5File();                            // closes (never throws)
  Hdf5File(Hdf5File&&) noexcept;
  Hdf5File& operator=(Hdf5File&&) noexcept;
  Hdf5File(const Hdf5File&) = delete;
  Hdf5File& operator=(const Hdf5File&) = delete;

  const std::string& path() const { return path_; }
  bool isOpen() const;
  void flush();                           // H5Fflush of the whole file: what is written survives a crash
  void close();                           // idempotent

  // ---- groups and links ----
  void createGroup(const std::string& group_path);              // creates missing parents too
  bool exists(const std::string& object_path) const;            // group or dataset, any depth
  std::vector<std::string> listGroup(const std::string& group_path) const;   // member names, sorted
  bool isDataset(const std::string& object_path) const;         // false for a group (or nothing there)

  // ---- attributes (on a group or dataset; "/" is the root) ----
  void setAttribute(const std::string& object_path, const std::string& name, const std::string& value);
  void setAttribute(const std::string& object_path, const std::string& name, double value);
  void setAttribute(const std::string& object_path, const std::string& name, std::int64_t value);
  bool hasAttribute(const std::string& object_path, const std::string& name) const;
  std::string stringAttribute(const std::string& object_path, const std::string& name) const;
  double doubleAttribute(const std::string& object_path, const std::string& name) const;
  std::int64_t intAttribute(const std::string& object_path, const std::string& name) const;
  std::vector<std::string> attributeNames(const std::string& object_path) const;   // in creation order
  // Whether the attribute is one floating-point number (what setAttribute(..., double) writes).
  bool isDoubleAttribute(const std::string& object_path, const std::string& name) const;

  // ---- fixed-size datasets: chunked and deflate-compressed (level 0: none), parents created ----
  template <class T>
  void writeDataset(const std::string& path, const T* data, std::uint64_t rows, std::uint64_t cols = 1,
                    int deflate_level = 4) {
    writeRaw(path, Hdf5ScalarOf<T>::value, data, rows, cols, deflate_level);
  }
  template <class T>
  void writeDataset(const std::string& path, const std::vector<T>& data, std::uint64_t cols = 1,
                    int deflate_level = 4) {
    writeRaw(path, Hdf5ScalarOf<T>::value, data.data(), data.size() / cols, cols, deflate_level);
  }

  // ---- extendible datasets (time series, events): rows grow, cols fixed ----
  template <class T>
  void createAppendable(const std::string& path, std::uint64_t cols, std::uint64_t chunk_rows,
                        int deflate_level = 4) {
    createAppendableRaw(path, Hdf5ScalarOf<T>::value, cols, chunk_rows, deflate_level);
  }
  template <class T>
  void appendRows(const std::string& path, const T* data, std::uint64_t rows) {
    appendRaw(path, Hdf5ScalarOf<T>::value, data, rows);
  }

  // Keeps the first `rows` rows of an extendible dataset (a restart drops what followed its checkpoint).
  void truncateRows(const std::string& path, std::uint64_t rows);
  // Unlinks a group or dataset (its space is not reclaimed inside the file).
  void remove(const std::string& object_path);
  // ---- rewriting a dataset in place (same element count; converted to the dataset's own type) ----
  void overwriteDataset(const std::string& path, const std::vector<double>& values);

  // ---- reading ----
  std::vector<std::uint64_t> shape(const std::string& path) const;   // dataset extents
  bool isFloatDataset(const std::string& path) const;                // a float dataset (not integers)
  // A 1-D or 2-D dataset of numbers converted to T, row-major; `shape_out` receives its dims. Throws
  // Hdf5Error, before allocating, if the dataset is not such an array or claims more data than it stores.
  template <class T>
  std::vector<T> read(const std::string& path, std::vector<std::uint64_t>* shape_out = nullptr) const {
    return read<T>(path, shape_out, nullptr);
  }
  // The same, plus the dataset's string attribute `attribute->name` into `attribute->value` ("" when the
  // dataset has none), from one opening of the dataset (a time series and its units).
  struct StringAttribute {
    std::string name, value;
  };
  template <class T>
  std::vector<T> read(const std::string& path, std::vector<std::uint64_t>* shape_out,
                      StringAttribute* attribute) const {
    std::vector<T> out;
    readRaw(path, Hdf5ScalarOf<T>::value, [&out](std::uint64_t n) {
      out.resize(static_cast<std::size_t>(n));
      return static_cast<void*>(out.data());
    }, shape_out, attribute);
    return out;
  }

 private:
  void writeRaw(const std::string& path, Hdf5Scalar type, const void* data, std::uint64_t rows, std::uint64_t cols,
                int deflate_level);
  void createAppendableRaw(const std::string& path, Hdf5Scalar type, std::uint64_t cols, std::uint64_t chunk_rows,
                           int deflate_level);
  void appendRaw(const std::string& path, Hdf5Scalar type, const void* data, std::uint64_t rows);
  // Checks the dataset, then asks `allocate` for a buffer of its element count and reads into it.
  void readRaw(const std::string& path, Hdf5Scalar type, const std::function<void*(std::uint64_t)>& allocate,
               std::vector<std::uint64_t>* shape_out, StringAttribute* attribute) const;

  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
};

}  // namespace icetank
