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
    json similarities = json::array(), floors = json::array(), cross = json::array();
    for (const auto& t : r.terms) {
        if (t.role == "remove") continue;
        similarities.push_back(t.similarity);
        floors.push_back(t.floor);
        cross.push_back(t.cross);
    }
    j["similarities"] = similarities;
    j["floors"] = floors;
    j["cross_similarities"] = cross;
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
                         {"cross", t.cross}});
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
