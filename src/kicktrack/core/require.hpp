#pragma once
// The checks every settings struct's validate() and every stage share; each
// throws kt::InputError (core/error.hpp) with the message "<what>: <detail>",
// `what` naming the settings ("smoothed method", "stationary detector", ...).
#include <string>
#include <string_view>

#include "kicktrack/core/types.hpp"

namespace kt {

/// Throws "<what>: <detail>" unless `ok`.
void require(bool ok, std::string_view what, std::string_view detail);

/// Throws "<what>: <field> must be > 0" unless `value` is a positive finite number.
void require_positive(double value, std::string_view what, std::string_view field);

/// Throws "<what>: <field> must be >= 0" unless `value` is a non-negative finite number.
void require_non_negative(double value, std::string_view what, std::string_view field);

/// The recording's nominal sample rate, Hz, for window lengths in samples.
/// Every reader sets ImuRecording::nominal_rate_hz (--rate-hz, else 1 / the
/// median of the positive time steps: io/recording_checks.hpp,
/// docs/input-formats.md), and so does the simulator; no stage estimates it
/// again. Throws kt::InputError naming the recording when it is not a positive
/// finite number (a recording not made by a reader or the simulator).
double nominal_rate_hz(const ImuRecording& rec);

}  // namespace kt
