// --dump's probes.csv: one row per baked probe, every grid in order, so the bake can
// be inspected in a spreadsheet or plotted. Columns: docs/probes.md "Dump".
#pragma once

#include <string>

#include "cooker/probes/bake_probes.h"
#include "platform/result.h"

namespace glim::cook {

// Written atomically (temp file + rename); the error names the file.
Status writeProbesCsv(const std::string& path, const ProbeBake& bake);

}  // namespace glim::cook
