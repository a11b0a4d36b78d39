#include "convert.hpp"

#include <pybind11/stl.h>

#include <fmt/format.h>

#include <cmath>
#include <string_view>

#include "kicktrack/core/error.hpp"
#include "kicktrack/core/units.hpp"
#include "kicktrack/io/recording_checks.hpp"
#include "kicktrack/io/write_results.hpp"

namespace kt::python {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles for the numpy views");

namespace {

void make_read_only(py::array& a) { a.attr("setflags")(py::arg("write") = false); }

}  // namespace

py::array view_f64(const double* data, std::size_t rows, std::size_t cols, std::size_t row_bytes, py::handle owner) {
  static const double kNone = 0.0;  // numpy needs a pointer even for 0 rows; it is never read
  if (!data) data = &kNone;
  const auto r = static_cast<py::ssize_t>(rows);
  const auto rb = static_cast<py::ssize_t>(row_bytes);
  py::array a = cols == 0 ? py::array(py::dtype::of<double>(), {r}, {rb}, data, owner)
                          : py::array(py::dtype::of<double>(), {r, static_cast<py::ssize_t>(cols)},
                                      {rb, static_cast<py::ssize_t>(sizeof(double))}, data, owner);
  make_read_only(a);
  return a;
}

py::array view_of(const std::vector<double>& v, py::handle owner) {
  return view_f64(v.data(), v.size(), 0, sizeof(double), owner);
}

py::array view_of(const std::vector<Vec3>& v, py::handle owner) {
  return view_f64(v.empty() ? nullptr : v.front().data(), v.size(), 3, sizeof(Vec3), owner);
}

py::array view_of(const std::vector<std::uint8_t>& v, py::handle owner) {
  static const std::uint8_t kNone = 0;
  py::array a(py::dtype::of<std::uint8_t>(), {static_cast<py::ssize_t>(v.size())}, {py::ssize_t{1}},
              v.empty() ? &kNone : v.data(), owner);
  make_read_only(a);
  return a;
}

py::array view_of(const std::vector<float>& v, py::handle owner) {
  static const float kNone = 0.0f;
  py::array a(py::dtype::of<float>(), {static_cast<py::ssize_t>(v.size())}, {py::ssize_t{sizeof(float)}},
              v.empty() ? &kNone : v.data(), owner);
  make_read_only(a);
  return a;
}

py::array view_records(const void* data, std::size_t rows, std::size_t itemsize, const std::vector<std::string>& names,
                       const std::vector<std::size_t>& offsets, py::handle owner) {
  py::list formats;
  for (std::size_t i = 0; i < names.size(); ++i) formats.append("<f8");
  py::dict spec;
  spec["names"] = py::cast(names);
  spec["formats"] = formats;
  spec["offsets"] = py::cast(offsets);
  spec["itemsize"] = itemsize;
  const py::dtype dt = py::dtype::from_args(spec);
  static const double kNone[8] = {};
  py::array a(dt, {static_cast<py::ssize_t>(rows)}, {static_cast<py::ssize_t>(itemsize)}, data ? data : kNone, owner);
  make_read_only(a);
  return a;
}

namespace {

/// The array `obj` as C-contiguous float64 with `cols` columns (0: 1-D), or InputError.
py::array_t<double, py::array::c_style> checked_array(py::handle obj, const char* name, std::size_t cols,
                                                      const std::string& source) {
  const auto fail = [&](const std::string& what) {
    throw InputError({source, {}, {}}, fmt::format("{}: {}", name, what));
  };
  const std::string shape_text = cols ? "(N, 3)" : "(N,)";
  py::array a;
  try {
    a = py::module_::import("numpy").attr("asarray")(obj);
  } catch (const py::error_already_set& e) {
    fail(fmt::format("not convertible to a numpy array ({}); a {} array of numbers expected", e.what(), shape_text));
  }
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    fail(fmt::format("dtype {} is not a real number type; a {} array of float64 (or integers) expected",
                     py::str(a.dtype()).cast<std::string>(), shape_text));
  const bool shape_ok = cols ? (a.ndim() == 2 && a.shape(1) == static_cast<py::ssize_t>(cols)) : a.ndim() == 1;
  if (!shape_ok) {
    std::string got = "(";
    for (py::ssize_t d = 0; d < a.ndim(); ++d) got += (d ? ", " : "") + std::to_string(a.shape(d));
    got += a.ndim() == 1 ? ",)" : ")";
    std::string hint;
    if (cols && a.ndim() == 2 && a.shape(0) == static_cast<py::ssize_t>(cols)) hint = " (transpose it: .T)";
    fail(fmt::format("shape {}; {} expected{}", got, shape_text, hint));
  }
  return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
}

/// Copies rows of three doubles, checking each value is finite and below `max_abs`.
std::vector<Vec3> copy_vec3(const py::array_t<double, py::array::c_style>& a, const char* name, double max_abs,
                            const char* unit, const std::string& source) {
  const std::size_t n = static_cast<std::size_t>(a.shape(0));
  const double* p = a.data();
  std::vector<Vec3> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      const double x = p[3 * i + static_cast<std::size_t>(c)];
      if (!std::isfinite(x))
        throw InputError({source, {}, i}, fmt::format("{}[{}, {}] is {}; finite values expected", name, i, c, x));
      if (std::abs(x) > max_abs)
        throw InputError({source, {}, i}, fmt::format("{}[{}, {}] = {} {} is beyond any MEMS sensor's range (|x| <= {} "
                                                      "{}); are the values in SI units?",
                                                      name, i, c, x, unit, max_abs, unit));
      out[i][c] = x;
    }
  }
  return out;
}

}  // namespace

ImuRecording recording_from_arrays(py::handle t_obj, py::handle accel_obj, py::handle gyro_obj, py::handle high_g_obj,
                                   const ArrayOptions& o) {
  o.read.validate();
  const std::string& src = o.source;
  const auto t = checked_array(t_obj, "t_s", 0, src);
  const auto accel = checked_array(accel_obj, "accel_mps2", 3, src);
  const auto gyro = checked_array(gyro_obj, "gyro_radps", 3, src);
  const std::size_t n = static_cast<std::size_t>(t.shape(0));
  const auto same_length = [&](const py::array& a, const char* name) {
    if (static_cast<std::size_t>(a.shape(0)) != n)
      throw InputError({src, {}, {}}, fmt::format("{} has {} rows but t_s has {} samples; one row per sample expected",
                                                  name, a.shape(0), n));
  };
  same_length(accel, "accel_mps2");
  same_length(gyro, "gyro_radps");
  if (n < 2)
    throw InputError({src, {}, {}}, fmt::format("{} sample(s); a recording of at least two samples expected", n));

  ImuRecording rec;
  rec.source = src;
  rec.format = "arrays";
  rec.t_s.assign(t.data(), t.data() + n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(rec.t_s[i]))
      throw InputError({src, {}, i}, fmt::format("t_s[{}] is {}; finite times in s expected", i, rec.t_s[i]));
    if (i > 0 && rec.t_s[i] < rec.t_s[i - 1])
      throw InputError({src, {}, i},
                       fmt::format("t_s[{}] = {} s is before t_s[{}] = {} s; non-decreasing times expected", i,
                                   rec.t_s[i], i - 1, rec.t_s[i - 1]));
  }
  const double max_accel = io::detail::kMaxPlausibleAccel_g * kStandardGravity_mps2;
  const double max_gyro = io::detail::kMaxPlausibleGyro_dps * kDegToRad;
  rec.accel_mps2 = copy_vec3(accel, "accel_mps2", max_accel, "m/s^2", src);
  rec.gyro_radps = copy_vec3(gyro, "gyro_radps", max_gyro, "rad/s", src);
  if (!high_g_obj.is_none()) {
    const auto high_g = checked_array(high_g_obj, "high_g_accel_mps2", 3, src);
    same_length(high_g, "high_g_accel_mps2");
    rec.high_g_accel_mps2 = copy_vec3(high_g, "high_g_accel_mps2", max_accel, "m/s^2", src);
    if (o.read.high_g_range_g) rec.high_g_full_scale_mps2 = *o.read.high_g_range_g * kStandardGravity_mps2;
  }
  io::detail::finish_times(rec, o.read.rate_hz, o.read.gap_warning_periods);
  io::detail::set_full_scales(rec, o.read);
  rec.sample_timing = o.read.sample_timing.value_or(SampleTiming::Instant);
  rec.sensor_delay_s = o.read.sensor_delay_s.value_or(0.0);
  return rec;
}

py::object from_json(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

py::list warnings_list(const std::vector<Warning>& warnings) {
  io::AnalysisResult r;  // kicks.json's writer, so the keys are those of the file
  r.warnings = warnings;
  return from_json(io::kicks_json(r))["warnings"];
}

void register_errors(py::module_& m) {
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  input_error.doc() =
      "Bad input: a malformed file, a bad array or a setting out of its range. A ValueError; its message is the "
      "command line's, and `file`, `line` (1-based) and `sample` (0-based) say where, or are None.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object err = py::reinterpret_borrow<py::object>(input_error.ptr())(e.what());
      const InputError::Where& w = e.where();
      err.attr("file") = w.file.empty() ? py::none() : py::object(py::str(w.file));
      err.attr("line") = w.line ? py::object(py::int_(*w.line)) : py::none();
      err.attr("sample") = w.sample ? py::object(py::int_(*w.sample)) : py::none();
      PyErr_SetObject(input_error.ptr(), err.ptr());
    }
  });
}

}  // namespace kt::python
