#include "tfs/edit/edit_report.h"

#include <nlohmann/json.hpp>

namespace tfs {

std::string editReportJson(const EditRequest& request, const EditResult& r) {
    using nlohmann::json;
    json j;
    j["energy"] = r.energy;
    j["metric"] = r.metric;
    j["optimizer"] = r.optimizer;
    // One entry per source in request order: a delete's source reports its kept region, the
    // remove region is in "terms".
    json similarities = json::array(), floors = json::array(), cross = json::array(),
         shares = json::array();
    for (const auto& t : r.terms) {
        if (t.role == "remove") continue;
        similarities.push_back(t.similarity);
        floors.push_back(t.floor);
        cross.push_back(t.cross);
        shares.push_back(t.visibilityShare >= 0 ? json(t.visibilityShare) : json(nullptr));
    }
    j["similarities"] = similarities;
    j["floors"] = floors;
    j["cross_similarities"] = cross;
    j["visibility_shares"] = shares;
    j["energy_parts"] = {{"image", r.imageEnergy},
                         {"visibility", r.visibilityEnergy},
                         {"smoothness", r.smoothness},
                         {"coherence", r.coherence}};
    j["notes"] = r.notes;
    json terms = json::array();
    for (const auto& t : r.terms)
        terms.push_back({{"operation", t.operation},
                         {"op", toString(request.operations[t.operation].op)},
                         {"source", t.source},
                         {"label", t.label},
                         {"role", t.role},
                         {"coefficient", t.coefficient},
                         {"target", t.target},
                         {"similarity", t.similarity},
                         {"floor", t.floor},
                         {"cross", t.cross},
                         {"presence", t.presence >= 0 ? json(t.presence) : json(nullptr)},
                         {"visibility_share",
                          t.visibilityShare >= 0 ? json(t.visibilityShare) : json(nullptr)}});
    j["terms"] = terms;
    j["generations"] = r.generations;
    j["evaluations"] = r.evaluations;
    j["linear_evaluations"] = r.linearEvaluations;
    j["seconds"] = r.seconds;
    j["search_seconds"] = r.searchSeconds;
    j["evaluations_per_second"] = r.searchSeconds > 0 ? r.evaluations / r.searchSeconds : 0.0;
    j["best_energy_per_generation"] = r.bestPerGeneration;
    j["mean_energy_per_generation"] = r.meanPerGeneration;
    j["stop_reason"] = r.stopReason;
    j["genome_size"] = r.genomeSize;
    j["cached_samples"] = r.cachedSamples;
    j["linear_energy"] = r.linear.energy;
    j["linear_weights"] = r.linear.weights;
    j["linear_similarities"] = r.linear.similarity;
    json linearShares = json::array();
    for (std::size_t i = 0; i < r.linear.visibilityShares.size(); ++i)
        if (r.terms[i].role != "remove")
            linearShares.push_back(r.linear.visibilityShares[i] >= 0
                                       ? json(r.linear.visibilityShares[i])
                                       : json(nullptr));
    j["linear_visibility_shares"] = linearShares;
    j["energy_below_linear"] = r.linear.energy - r.energy;
    const auto& s = request.optimizerSettings;
    j["settings"] = {{"population", s.population},
                     {"crossover", s.crossover},
                     {"mutation", s.mutation},
                     {"max_generations", s.maxGenerations},
                     {"elitism", s.elitism},
                     {"stall_generations", s.stallGenerations},
                     {"seed", s.seed},
                     {"size", {request.render.width, request.render.height}},
                     {"threshold", request.metricOptions.threshold}};
    return j.dump(2) + "\n";
}

}  // namespace tfs
