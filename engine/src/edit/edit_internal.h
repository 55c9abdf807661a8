#pragma once
#include "tfs/edit/edit.h"
#include "tfs/edit/energy.h"

namespace tfs::edit_detail {

/// Throws InputError naming the operation and source: votes/alphas outside [0, 1] or NaN, a
/// blend without two sources, a delete without exactly one source and its region, masks of the
/// wrong size or empty, an empty request.
void validateRequest(const EditRequest& request);

/// Fills every term's floor (S of a blank background image) and cross-similarities (S of each
/// term's source image against it).
void reportReachability(const EditEnergy& energy, std::vector<TermReport>& terms,
                        const std::vector<Image>& sourceImages, const RenderSettings& render);

}  // namespace tfs::edit_detail
