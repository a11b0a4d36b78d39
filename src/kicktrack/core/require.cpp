#include "kicktrack/core/require.hpp"

#include <cmath>

#include "kicktrack/core/error.hpp"

namespace kt {

void require(bool ok, std::string_view what, std::string_view detail) {
  if (!ok) throw InputError({}, std::string(what) + ": " + std::string(detail));
}

void require_positive(double value, std::string_view what, std::string_view field) {
  require(value > 0.0 && std::isfinite(value), what, std::string(field) + " must be > 0");
}

void require_non_negative(double value, std::string_view what, std::string_view field) {
  require(value >= 0.0 && std::isfinite(value), what, std::string(field) + " must be >= 0");
}

double nominal_rate_hz(const ImuRecording& rec) {
  if (!(rec.nominal_rate_hz > 0.0 && std::isfinite(rec.nominal_rate_hz)))
    throw InputError({rec.source, {}, {}},
                     "the recording has no sample rate (ImuRecording::nominal_rate_hz, set by every reader); a "
                     "positive rate in Hz expected");
  return rec.nominal_rate_hz;
}

}  // namespace kt
