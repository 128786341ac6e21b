// The validation radar: a 76 GHz FMCW scanning radar defined here, not a sensor preset, so the
// whole-chain checks keep their references (1.8 deg Gaussian beams, 0.1736 m bins, Hann window)
// whatever the presets become. Strong transmitter (SNR >> 40 dB), no leakage ring, no clutter
// floor: the checks see the scene physics alone.
#pragma once

#include "sensors/radar/radar_config.h"
#include "sensors/radar/scan.h"
#include "sim/core/json_io.h"

namespace raysense::validation {

// One-way -3 dB beamwidth of the validation radar's Gaussian cuts (azimuth and elevation).
constexpr double kReferenceBeamwidthDeg = 1.8;

// The validation radar with a JSON merge patch (sensors/radar/presets.h rules) on top.
radar::RadarConfig reference_radar(const core::Json& overrides = core::Json::object());

// {"scan": sector from start to stop with `count` azimuths}, for reference_radar's overrides: the
// radar module's one definition (sensors/radar/scan.h), which the radar tests use too.
using radar::sector_scan;

}  // namespace raysense::validation
