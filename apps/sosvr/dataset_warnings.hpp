#pragma once
// Datasets read for a command, each implausible SOS length warned about in one line naming the manifest: the dataset
// still loads (a capture rig may be odd on purpose).
#include <string>

#include "sosvr/core/data/sos_dataset.hpp"
#include "sosvr/core/data/sos_texels.hpp"

namespace sosvr::app {

/// One warning line on stderr per implausible SOS length of `params` (SosParams::plausibilityWarnings), naming `where`.
void warnImplausible(const SosParams& params, const std::string& where);
/// readSosDataset, then one warning line on stderr per implausible SOS length (SosParams::plausibilityWarnings),
/// naming the manifest: the dataset still loads.
SosDataset readSosDatasetWarning(const std::string& folder, SosReadTimes* times = nullptr);
/// The same for a dataset read for upload (readSosTexels).
SosTexels readSosTexelsWarning(const std::string& folder);

}  // namespace sosvr::app
