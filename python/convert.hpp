#pragma once
// Conversions between Python values and the library's types, for the
// `kicktrack` extension module (docs/python.md):
//   * read-only numpy views of C++ vectors, kept alive by the Python object
//     that owns them (no copy: the array's `base` is that object);
//   * checked copies of numpy arrays into an ImuRecording (a bad array throws
//     kt::InputError naming the array and the sample, never crashes);
//   * JSON text (what the library writes to files) into Python objects, and
//     kt::InputError into the Python exception kicktrack.InputError.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "kicktrack/core/types.hpp"
#include "kicktrack/io/read.hpp"

namespace kt::python {

namespace py = pybind11;

/// A read-only float64 view of `rows` x `cols` values starting at `data`, rows
/// `row_bytes` apart (cols == 0: a 1-D array of `rows`), kept alive by `owner`.
py::array view_f64(const double* data, std::size_t rows, std::size_t cols, std::size_t row_bytes, py::handle owner);

/// Views of the library's per-sample vectors (Vec3 is three packed doubles).
py::array view_of(const std::vector<double>& v, py::handle owner);
py::array view_of(const std::vector<Vec3>& v, py::handle owner);
py::array view_of(const std::vector<std::uint8_t>& v, py::handle owner);
py::array view_of(const std::vector<float>& v, py::handle owner);

/// A numpy structured array of `rows` records of `itemsize` bytes at `data`
/// with float64 fields `names` at `offsets` (bytes), read-only, kept alive by `owner`.
py::array view_records(const void* data, std::size_t rows, std::size_t itemsize, const std::vector<std::string>& names,
                       const std::vector<std::size_t>& offsets, py::handle owner);

/// How an ImuRecording is made from arrays (kicktrack.Recording(...)): the
/// reader options that apply to values already in SI units.
struct ArrayOptions {
  std::string source = "arrays";
  io::ReadSettings read;  ///< accel/gyro/high-g ranges, rate_hz, sample_timing, sensor_delay_s
};

/// t_s (N,), accel_mps2 (N,3), gyro_radps (N,3) and optionally
/// high_g_accel_mps2 (N,3) into a recording with the reader's time checks
/// and warnings (io/recording_checks.hpp). Throws kt::InputError on a wrong
/// dtype, shape or length, a non-finite value, time going backwards, or a
/// value beyond any MEMS sensor's range; the message names array and sample.
ImuRecording recording_from_arrays(py::handle t_s, py::handle accel_mps2, py::handle gyro_radps,
                                   py::handle high_g_accel_mps2, const ArrayOptions& options);

/// json.loads(text).
py::object from_json(const std::string& text);

/// The library's warnings as kicks.json writes them: dicts {code, message, time_s}.
py::list warnings_list(const std::vector<Warning>& warnings);

/// Registers kicktrack.InputError (a ValueError with attributes file, line,
/// sample) and the translator that raises it for kt::InputError.
void register_errors(py::module_& m);

}  // namespace kt::python
