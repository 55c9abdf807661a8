#pragma once
// The report of one edit as JSON (report.json of `tfstudio-cli edit`; docs/formats.md).
#include <string>

#include "tfs/edit/edit.h"

namespace tfs {

/// Pretty-printed JSON: energy, similarities (per source in request order; for a delete, the
/// kept region's), metric, floors, cross-similarities, generations, evaluations, seconds, the
/// per-generation best and mean energy, the linear baseline, and every term in detail.
std::string editReportJson(const EditRequest& request, const EditResult& result);

}  // namespace tfs
