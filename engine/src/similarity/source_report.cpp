#include "tfs/similarity/source_report.h"

namespace tfs {

double floorOf(const SimilarityMetric& metric, const PreparedSource& source, int width, int height,
               Rgb8 background) {
    Image blank(width, height);
    for (std::size_t i = 0; i < blank.rgb.size(); i += 3) {
        blank.rgb[i] = background[0];
        blank.rgb[i + 1] = background[1];
        blank.rgb[i + 2] = background[2];
    }
    return metric.score(source, *metric.prepareTarget(blank));
}

std::vector<std::vector<double>> crossSimilarity(
    const SimilarityMetric& metric, const std::vector<const PreparedSource*>& sources,
    const std::vector<const PreparedTarget*>& targets) {
    std::vector<std::vector<double>> cross(sources.size());
    for (std::size_t i = 0; i < sources.size(); ++i) {
        cross[i].reserve(targets.size());
        for (const PreparedTarget* target : targets)
            cross[i].push_back(metric.score(*sources[i], *target));
    }
    return cross;
}

std::vector<SourceReport> reportSources(const SimilarityMetric& metric,
                                        const std::vector<SourceInput>& sources, Rgb8 background) {
    std::vector<std::unique_ptr<PreparedSource>> prepared;
    std::vector<std::unique_ptr<PreparedTarget>> targets;
    for (const SourceInput& input : sources) {
        if (input.image == nullptr) throw InputError("source image is missing");
        if (!prepared.empty() && (input.image->width != prepared.front()->width() ||
                                  input.image->height != prepared.front()->height()))
            throw InputError("source images differ in size");
        prepared.push_back(metric.prepareSource(*input.image, input.mask));
        targets.push_back(metric.prepareTarget(*input.image));
    }
    std::vector<SourceReport> reports;
    for (const auto& source : prepared) {
        SourceReport report;
        report.maskPixels = source->maskPixels();
        report.edgePixels = source->edgePixels();
        report.problem = source->problem();
        if (source->scorable()) {
            report.floor = floorOf(metric, *source, source->width(), source->height(), background);
            for (const auto& target : targets)
                report.cross.push_back(metric.score(*source, *target));
        }
        reports.push_back(std::move(report));
    }
    return reports;
}

}  // namespace tfs
