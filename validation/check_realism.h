// The realism metrics (realism_metrics.h) of a simulated street sequence against real Navtech
// frames as a check of the `raysense validate` report (issue 11's "Must show" as rows), so the
// report says where simulated frames stand against real captures next to the physics checks.
// Unlike the physics checks it needs two folders (a real RADIATE sequence and a simulated one),
// so it is not in all_checks(): `raysense validate --realism-real DIR --realism-sim DIR` adds it.
#pragma once

#include <optional>
#include <string>

#include "validation/check.h"
#include "validation/realism_report.h"

namespace raysense::validation {

// Compares the simulated sequence with the real frames `real_frames` (default 6-9) after fitting
// the simulated run's output stage (offset and scale, validation/output_stage_fit.h) on the real
// frames `fit_frames` (default 1-5; nullopt: the run's own stage, e.g. for a real folder as
// "simulated"); InputError at --realism-frames if the two sets overlap. Rows: every structure
// metric of issue 11's table within the real frames' [min, max] (reference = middle, tolerance =
// half the spread; a single real frame gives +-30 %), background median within +-4 grey of the real
// one, zeros 0.5-8 %, no pixel above 200, shadow (dark-sector) median at most 18. InputError naming
// the folder if one is not a RADIATE sequence.
CheckReport check_realism(const std::string& real_dir, const std::string& sim_dir,
                          FrameRange real_frames = {6, 9},
                          std::optional<FrameRange> fit_frames = FrameRange{1, 5});

}  // namespace raysense::validation
