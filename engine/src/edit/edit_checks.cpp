#include <algorithm>
#include <cmath>

#include "edit_internal.h"
#include "tfs/core/error.h"

namespace tfs::edit_detail {

void validateRequest(const EditRequest& req) {
    if (req.operations.empty()) throw InputError("the edit has no operations");
    for (std::size_t o = 0; o < req.operations.size(); ++o) {
        const auto& op = req.operations[o];
        const std::string where =
            "operation " + std::to_string(o + 1) + " (" + toString(op.op) + ")";
        if (op.sources.empty()) throw InputError(where + " has no sources");
        if (op.op == EditOp::Blend && op.sources.size() != 2)
            throw InputError(where + " needs exactly two sources, got " +
                             std::to_string(op.sources.size()));
        if (op.op == EditOp::Delete && op.sources.size() != 1)
            throw InputError(where + " takes one source TF");
        for (std::size_t s = 0; s < op.sources.size(); ++s) {
            const auto& src = op.sources[s];
            const std::string who =
                where + ", source " + std::to_string(s + 1) + " (" + src.label + ")";
            const char* name = op.op == EditOp::Blend ? "alpha" : "vote";
            if (op.op != EditOp::Delete && !(src.weight >= 0.0 && src.weight <= 1.0))
                throw InputError(who + ": " + name + " " + std::to_string(src.weight) +
                                 " lies outside [0, 1]");
            if (src.target && !(*src.target >= 0.0 && *src.target <= 1.0))
                throw InputError(who + ": target similarity " + std::to_string(*src.target) +
                                 " lies outside [0, 1]");
            if (op.op == EditOp::Delete && !src.mask)
                throw InputError(who + ": a delete needs the region to remove (a mask or rect)");
            if (src.mask) {
                if (src.mask->width != req.render.width || src.mask->height != req.render.height)
                    throw InputError(who + ": mask is " + std::to_string(src.mask->width) + "x" +
                                     std::to_string(src.mask->height) + ", the edit renders " +
                                     std::to_string(req.render.width) + "x" +
                                     std::to_string(req.render.height));
                const std::size_t selected = src.mask->count();
                if (selected == 0) throw InputError(who + ": mask selects no pixels");
                if (op.op == EditOp::Delete && selected == src.mask->values.size())
                    throw InputError(who +
                                     ": the region to remove covers the whole image, "
                                     "nothing is left to keep");
            }
        }
    }
}

void reportReachability(const EditEnergy& energy, std::vector<TermReport>& reports,
                        const std::vector<Image>& sourceImages, const RenderSettings& render) {
    const auto& metric = energy.metric();
    Image blank(render.width, render.height);
    for (std::size_t i = 0; i < blank.rgb.size(); ++i)
        blank.rgb[i] = static_cast<std::uint8_t>(std::lround(render.background[i % 3] * 255.0f));
    const auto blankTarget = metric.prepareTarget(blank);
    std::vector<std::unique_ptr<PreparedTarget>> images;
    for (const auto& img : sourceImages) images.push_back(metric.prepareTarget(img));
    const auto& terms = energy.terms();
    for (std::size_t i = 0; i < terms.size(); ++i) {
        const PreparedSource& src = energy.source(terms[i].source);
        reports[i].floor = metric.score(src, *blankTarget);
        for (const auto& target : images) reports[i].cross.push_back(metric.score(src, *target));
    }
}

}  // namespace tfs::edit_detail
