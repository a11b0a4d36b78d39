// The `kicktrack` Python extension module: the C++ library for notebooks
// (docs/python.md). Every algorithm is the library's; this layer converts
// arguments and results and releases the GIL while the library works.
#include "convert.hpp"
#include "objects.hpp"

PYBIND11_MODULE(kicktrack, m) {
  m.doc() = R"(kicktrack: 3D reconstruction of a football kick from a foot-mounted 6-axis IMU.

    import kicktrack
    rec = kicktrack.read("examples/gentle-kick/recording.hex.txt")
    res = kicktrack.analyze(rec)              # the pipeline of `kicktrack analyze`
    res.kicks                                 # DataFrame, the columns of kicks.json
    res.trajectory                            # structured array, the fields of trajectory.csv
    rec2, truth = kicktrack.simulate(104, scenario="paper")

Settings are the command line's options without the dashes ('-' -> '_'), in the
same units; bad input raises kicktrack.InputError (a ValueError).)";
  m.attr("__version__") = KICKTRACK_VERSION;
  kt::python::register_errors(m);
  kt::python::bind_recording(m);
  kt::python::bind_result(m);
  kt::python::bind_calibrate(m);
  kt::python::bind_analyze(m);
  kt::python::bind_simulate(m);
  kt::python::bind_validate(m);
}
