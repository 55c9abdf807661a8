// Reading a validity suite (validity.h; the format is in docs/metric-check.md).
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "tfs/core/atomic_file.h"
#include "tfs/core/error.h"
#include "tfs/core/json_error.h"
#include "tfs/edit/validity.h"
#include "tfs/tf/tf_io.h"

namespace tfs {
namespace {

using nlohmann::json;

class SuiteReader {
  public:
    explicit SuiteReader(std::filesystem::path path)
        : path_(std::move(path)), base_(path_.parent_path()) {}

    [[noreturn]] void fail(const std::string& where, const std::string& problem) const {
        throw InputError(path_.string(), where + ": " + problem);
    }

    void allowOnly(const json& j, const std::string& where, std::set<std::string> keys) const {
        if (!j.is_object()) fail(where, "must be a JSON object");
        for (const auto& [k, v] : j.items())
            if (!keys.count(k)) fail(where, "unknown key '" + k + "'");
    }

    std::string text(const json& j, const std::string& key, const std::string& where,
                     bool required = true) const {
        if (!j.contains(key)) {
            if (required) fail(where, "'" + key + "' is missing");
            return {};
        }
        if (!j[key].is_string()) fail(where, "'" + key + "' must be a string");
        return j[key].get<std::string>();
    }

    TransferFunction tf(const json& j, const std::string& where) const {
        if (!j.is_string()) fail(where, "a TF is named by its file");
        std::filesystem::path p = j.get<std::string>();
        return loadTransferFunction(p.is_absolute() ? p : base_ / p);
    }

    ValidityCandidate candidate(const std::string& name, const json& j,
                                const std::string& where) const {
        allowOnly(j, where,
                  {"tf", "mix", "weights", "progress", "grain", "amplitude", "seed", "noise",
                   "blank", "shift", "of"});
        ValidityCandidate c;
        c.name = name;
        if (j.contains("tf")) {
            c.tfs.push_back(tf(j["tf"], where + ".tf"));
        } else if (j.contains("mix")) {
            c.kind = ValidityCandidate::Kind::Mix;
            if (!j["mix"].is_array() || j["mix"].empty()) fail(where, "'mix' lists TF files");
            for (const auto& t : j["mix"]) c.tfs.push_back(tf(t, where + ".mix"));
            if (j.contains("progress")) {
                c.kind = ValidityCandidate::Kind::Progress;
                if (c.tfs.size() != 2) fail(where, "a progress mix takes two TFs");
                if (!j["progress"].is_number() || j["progress"].get<double>() < 0 ||
                    j["progress"].get<double>() > 1)
                    fail(where, "'progress' lies in [0, 1]");
                c.progress = j["progress"].get<double>();
                return c;
            }
            if (!j.contains("weights") || !j["weights"].is_array() ||
                j["weights"].size() != c.tfs.size())
                fail(where, "'weights' must give one weight per mixed TF");
            for (const auto& w : j["weights"]) {
                if (!w.is_number() || w.get<double>() < 0 || w.get<double>() > 1)
                    fail(where, "mix weights lie in [0, 1]");
                c.weights.push_back(w.get<double>());
            }
        } else if (j.contains("grain")) {
            c.kind = ValidityCandidate::Kind::Grain;
            c.of = text(j, "grain", where);
            c.amplitude = j.value("amplitude", 0.5);
            if (!(c.amplitude > 0 && c.amplitude <= 1)) fail(where, "'amplitude' lies in (0, 1]");
            if (j.contains("seed") && !j["seed"].is_number_unsigned())
                fail(where, "'seed' is a whole number >= 0");
            c.seed = j.value("seed", std::uint64_t(1));
        } else if (j.contains("noise")) {
            c.kind = ValidityCandidate::Kind::Noise;
            if (!j["noise"].is_number_unsigned()) fail(where, "'noise' is a seed (>= 0)");
            c.seed = j["noise"].get<std::uint64_t>();
        } else if (j.contains("blank")) {
            c.kind = ValidityCandidate::Kind::Blank;
        } else if (j.contains("shift")) {
            c.kind = ValidityCandidate::Kind::Shift;
            const auto& s = j["shift"];
            if (!s.is_array() || s.size() != 2 || !s[0].is_number_integer() ||
                !s[1].is_number_integer() || std::fabs(s[0].get<double>()) > 1e6 ||
                std::fabs(s[1].get<double>()) > 1e6)
                fail(where, "'shift' is [dx, dy] in whole pixels");
            c.dx = s[0].get<int>();
            c.dy = s[1].get<int>();
            c.of = text(j, "of", where);
        } else {
            fail(where, "a candidate needs tf, mix, grain, noise, blank or shift");
        }
        return c;
    }

    ValidityCase suiteCase(const json& j, const std::string& where) const {
        allowOnly(j, where, {"name", "kind", "about", "edit", "candidates", "rankings", "scores"});
        ValidityCase c;
        c.name = text(j, "name", where);
        c.kind = text(j, "kind", where);
        c.about = text(j, "about", where, false);
        if (!j.contains("edit") || !j["edit"].is_object()) fail(where, "'edit' must be an object");
        c.volume = text(j["edit"], "volume", where + ".edit");
        const EditSpec spec =
            parseEditSpec(j["edit"].dump(), base_, path_.string() + " (" + where + ".edit)");
        // A suite's phantoms have no patient frame to resolve a view against.
        if (spec.hasNamedViews())
            fail(where + ".edit", "named views are not supported here (give the angles)");
        c.request = spec.request;
        if (c.volume.rfind("phantom:", 0) != 0) c.volume = spec.volume.string();
        const json& cands = j.value("candidates", json::object());
        if (!cands.is_object()) fail(where, "'candidates' maps names to candidates");
        for (const auto& [name, cj] : cands.items())
            c.candidates.push_back(candidate(name, cj, where + ".candidates." + name));
        auto find = [&](const std::string& name,
                        const std::string& at) -> const ValidityCandidate& {
            for (const auto& k : c.candidates)
                if (k.name == name) return k;
            fail(at, "names no candidate '" + name + "'");
        };
        for (const auto& k : c.candidates)
            if (!k.of.empty()) {
                const auto& base = find(k.of, where + ".candidates." + k.name);
                if (k.kind == ValidityCandidate::Kind::Grain && base.isImage())
                    fail(where + ".candidates." + k.name, "grain needs a TF candidate");
            }
        for (std::size_t i = 0; i < j.value("rankings", json::array()).size(); ++i) {
            const json& r = j["rankings"][i];
            const std::string at = where + ".rankings[" + std::to_string(i) + "]";
            allowOnly(r, at, {"better", "worse", "why"});
            ValidityRanking rank{text(r, "better", at), text(r, "worse", at),
                                 text(r, "why", at, false)};
            if (find(rank.better, at).isImage() || find(rank.worse, at).isImage())
                fail(at, "rankings compare TF candidates (an image has no object-space energy)");
            c.rankings.push_back(std::move(rank));
        }
        for (std::size_t i = 0; i < j.value("scores", json::array()).size(); ++i) {
            const json& s = j["scores"][i];
            const std::string at = where + ".scores[" + std::to_string(i) + "]";
            allowOnly(s, at, {"image", "term", "min", "max"});
            ValidityScore score;
            score.image = text(s, "image", at);
            (void)find(score.image, at);
            if (s.contains("term")) {
                if (!s["term"].is_number_integer() || s["term"].get<int>() < 0)
                    fail(at, "'term' is a term index (>= 0)");
                score.term = s["term"].get<int>();
            }
            if (s.contains("min")) score.min = s["min"].get<double>();
            if (s.contains("max")) score.max = s["max"].get<double>();
            if (!score.min && !score.max) fail(at, "a score check needs 'min' or 'max'");
            c.scores.push_back(std::move(score));
        }
        if (c.rankings.empty() && c.scores.empty()) fail(where, "has no rankings and no scores");
        return c;
    }

  private:
    std::filesystem::path path_, base_;
};

}  // namespace

ValiditySuite loadValiditySuite(const std::filesystem::path& path) {
    const std::string content = readFile(path);
    json j;
    try {
        j = json::parse(content);
    } catch (const json::exception& e) {  // parse_error, or out_of_range for a huge number
        throw InputError(path.string(), "not valid JSON (" + jsonErrorMessage(e.what()) + ")");
    }
    const SuiteReader r(path);
    r.allowOnly(j, "suite", {"version", "about", "cases"});
    if (!j.contains("version") || !j["version"].is_number_integer() ||
        j["version"].get<double>() != 1)
        r.fail("version", "must be 1");
    if (!j.contains("cases") || !j["cases"].is_array() || j["cases"].empty())
        r.fail("cases", "must be a non-empty array");
    ValiditySuite suite;
    suite.path = path;
    try {
        for (std::size_t i = 0; i < j["cases"].size(); ++i) {
            const std::string where = "cases[" + std::to_string(i) + "]";
            suite.cases.push_back(r.suiteCase(j["cases"][i], where));
            for (std::size_t k = 0; k + 1 < suite.cases.size(); ++k)
                if (suite.cases[k].name == suite.cases.back().name)
                    r.fail(where, "a second case named '" + suite.cases.back().name + "'");
        }
    } catch (const json::exception& e) {
        throw InputError(path.string(), jsonErrorMessage(e.what()));
    }
    return suite;
}

}  // namespace tfs
