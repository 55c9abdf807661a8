// Running a validity suite: every case's candidates scored by each energy with the same
// EditProblem an edit minimises, so what the suite measures is what the search optimises.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "tfs/core/color.h"
#include "tfs/core/error.h"
#include "tfs/core/phantoms.h"
#include "tfs/edit/edit_problem.h"
#include "tfs/edit/tf_encoding.h"
#include "tfs/edit/validity.h"
#include "tfs/io/volume_io.h"
#include "tfs/text/font.h"
#include "tfs/tf/lut.h"

namespace tfs {
namespace {

Volume loadCaseVolume(const std::string& volume) {
    if (volume.rfind("phantom:", 0) != 0) return loadVolume(volume);
    // phantom:NAME:SIZE
    const std::string rest = volume.substr(8);
    const std::size_t colon = rest.find(':');
    int size = 64;
    if (colon != std::string::npos) {
        try {
            size = std::stoi(rest.substr(colon + 1));
        } catch (const std::exception&) {
            throw InputError(volume, "a phantom is phantom:NAME:SIZE");
        }
    }
    return phantom::makePhantom(rest.substr(0, colon), size);
}

// The base TF's opacity multiplied along the value axis by 1 + a u, u uniform in [-1, 1], on 256
// steps across its opacity points' span: the grain a badly regularised search produces.
TransferFunction grainy(const TransferFunction& base, double amplitude, std::uint64_t seed) {
    if (is2D(base)) throw InputError("a grain candidate needs a 1D TF");
    const auto& tf = std::get<TransferFunction1D>(base);
    TransferFunction1D out = tf;
    const double lo = tf.opacity.front().x, hi = tf.opacity.back().x;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    out.opacity.clear();
    constexpr int kSteps = 256;
    for (int i = 0; i <= kSteps; ++i) {
        const double x = lo + (hi - lo) * i / kSteps;
        out.opacity.push_back(
            {x, std::clamp(tf.opacityAt(x) * (1.0 + amplitude * u(rng)), 0.0, 1.0)});
    }
    return out;
}

Image noiseImage(int w, int h, std::uint64_t seed) {
    Image image(w, h);
    std::mt19937_64 rng(seed);
    for (auto& v : image.rgb) v = static_cast<std::uint8_t>(rng() & 0xff);
    return image;
}

Image blankImage(int w, int h, const Rgb& background) {
    Image image(w, h);
    for (std::size_t i = 0; i < image.rgb.size(); ++i)
        image.rgb[i] = static_cast<std::uint8_t>(std::lround(background[i % 3] * 255.0f));
    return image;
}

Image shifted(const Image& in, int dx, int dy, const Rgb& background) {
    Image out = blankImage(in.width, in.height, background);
    for (int y = 0; y < in.height; ++y)
        for (int x = 0; x < in.width; ++x) {
            const int sx = x - dx, sy = y - dy;
            if (sx < 0 || sy < 0 || sx >= in.width || sy >= in.height) continue;
            std::copy_n(in.pixel(sx, sy), 3, out.pixel(x, y));
        }
    return out;
}

std::string fixed(double v, int digits = 3) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

// The mix (1 - w) A + w B whose image is `progress` of the way from A's to B's on screen,
// dA / (dA + dB) in mean delta E; bisection on w (the share grows with w).
TransferFunction perceptualMix(const std::vector<TransferFunction>& tfs, double progress,
                               const EditProblem& problem) {
    const auto encoding = makeEncoding(tfs);
    auto image = [&](double w) {
        Image out;
        (void)problem.evaluate(
            buildLut(encoding->linearTf(std::vector<double>{1.0 - w, w}), problem.domain()), 0,
            &out);
        return out;
    };
    const Image a = image(0.0), b = image(1.0);
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 14; ++i) {
        const double w = 0.5 * (lo + hi);
        const Image m = image(w);
        const double da = meanLabDifference(a, m), db = meanLabDifference(m, b);
        (da + db > 0 && da / (da + db) < progress ? lo : hi) = w;
    }
    const double w = 0.5 * (lo + hi);
    return encoding->linearTf(std::vector<double>{1.0 - w, w});
}

struct Scored {
    Image image;
    EditProblem::Evaluation value;
    bool hasTf = false;
};

// Candidates in dependency order (grain and shift after what they change).
std::map<std::string, Scored> scoreCandidates(const ValidityCase& c, EditProblem& problem) {
    std::map<std::string, Scored> out;
    std::map<std::string, TransferFunction> tfs;
    const RenderSettings& render = c.request.render;
    auto scoreTf = [&](const std::string& name, const TransferFunction& tf) {
        Scored s;
        s.value = problem.evaluate(buildLut(tf, problem.domain()), 0, &s.image);
        s.hasTf = true;
        tfs.emplace(name, tf);
        out.emplace(name, std::move(s));
    };
    auto scoreImage = [&](const std::string& name, Image image) {
        Scored s;
        s.value = problem.evaluateImage(image);
        s.image = std::move(image);
        out.emplace(name, std::move(s));
    };
    for (int pass = 0; pass < 2; ++pass)
        for (const auto& k : c.candidates) {
            const bool dependent = !k.of.empty();
            if (dependent != (pass == 1)) continue;
            using Kind = ValidityCandidate::Kind;
            switch (k.kind) {
                case Kind::Tf:
                    scoreTf(k.name, k.tfs.front());
                    break;
                case Kind::Mix:
                    scoreTf(k.name, makeEncoding(k.tfs)->linearTf(k.weights));
                    break;
                case Kind::Progress:
                    scoreTf(k.name, perceptualMix(k.tfs, k.progress, problem));
                    break;
                case Kind::Grain:
                    scoreTf(k.name, grainy(tfs.at(k.of), k.amplitude, k.seed));
                    break;
                case Kind::Noise:
                    scoreImage(k.name, noiseImage(render.width, render.height, k.seed));
                    break;
                case Kind::Blank:
                    scoreImage(k.name, blankImage(render.width, render.height, render.background));
                    break;
                case Kind::Shift:
                    scoreImage(k.name, shifted(out.at(k.of).image, k.dx, k.dy, render.background));
                    break;
            }
        }
    return out;
}

// The candidates side by side, each labelled with its name and energy.
void writeSheet(const ValidityCase& c, const std::map<std::string, Scored>& scored,
                const std::filesystem::path& file) {
    const text::Font font(14);
    std::vector<Image> tiles;
    for (const auto& k : c.candidates) {
        const Scored& s = scored.at(k.name);
        Image tile(s.image.width, s.image.height + 22);
        std::fill(tile.rgb.begin(), tile.rgb.end(), 255);
        for (int y = 0; y < s.image.height; ++y)
            std::copy_n(s.image.pixel(0, y), 3 * s.image.width, tile.pixel(0, y));
        const std::string label = k.name + (s.hasTf ? "  E " + fixed(s.value.energy) : "  (image)");
        font.draw(tile, tile.width / 2, tile.height - 6, label, {0, 0, 0}, text::Align::Center);
        tiles.push_back(std::move(tile));
    }
    std::vector<const Image*> row;
    for (const Image& t : tiles) row.push_back(&t);
    writePng(file, sideBySide(row));
}

std::string safeName(std::string s) {
    for (char& ch : s)
        if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-') ch = '_';
    return s;
}

void runCase(const ValidityCase& c, const PreparedVolume& volume, const std::string& energy,
             const ValidityOptions& options, ValidityReport& report) {
    EditRequest request = c.request;
    request.metric = energy;
    request.render.threads = options.threads;
    auto check = [&](std::string label, std::string why) {
        ValidityCheck k;
        k.caseName = c.name;
        k.kind = c.kind;
        k.label = std::move(label);
        k.why = std::move(why);
        return k;
    };
    std::unique_ptr<EditProblem> problem;
    std::string refused;
    try {
        problem = std::make_unique<EditProblem>(volume, request,
                                                EditProblem::Options{.restrictToGenome = false});
    } catch (const InputError& e) {
        refused = e.what();  // e.g. contour on a source without edges: the energy cannot judge
    }
    std::map<std::string, Scored> scored;
    if (problem) scored = scoreCandidates(c, *problem);
    auto describe = [&](const std::string& name) {
        const auto& v = scored.at(name).value;
        std::string d = name + ": S";
        for (double s : v.similarity) d += " " + fixed(s, 2);
        bool any = false;
        for (double p : v.presence) any = any || p >= 0;
        if (any) {
            d += ", P";
            for (double p : v.presence) d += p >= 0 ? " " + fixed(p, 2) : " -";
        }
        return d;
    };
    for (const auto& r : c.rankings) {
        ValidityCheck k = check(r.better + " < " + r.worse, r.why);
        if (problem) {
            k.left = scored.at(r.better).value.energy;
            k.right = scored.at(r.worse).value.energy;
            k.passed = k.left < k.right;
            k.detail = describe(r.better) + "; " + describe(r.worse);
        } else {
            k.why = "energy refused the case: " + refused;
        }
        report.checks.push_back(std::move(k));
    }
    for (const auto& s : c.scores) {
        const std::size_t terms = problem ? problem->terms().size() : 1;
        for (std::size_t t = 0; t < terms; ++t) {
            if (s.term >= 0 && std::size_t(s.term) != t) continue;
            std::string bound = s.min ? ">= " + fixed(*s.min, 2) : "";
            if (s.max) bound += (bound.empty() ? "<= " : ", <= ") + fixed(*s.max, 2);
            ValidityCheck k =
                check("S(" + s.image + ", source " + std::to_string(t + 1) + ") " + bound, "");
            if (problem) {
                const double v = scored.at(s.image).value.similarity.at(t);
                k.left = v;
                k.right = s.min ? *s.min : *s.max;
                k.passed = (!s.min || v >= *s.min) && (!s.max || v <= *s.max);
            } else {
                k.why = "energy refused the case: " + refused;
            }
            report.checks.push_back(std::move(k));
        }
    }
    if (problem && !options.imageDir.empty()) {
        const auto dir = options.imageDir / safeName(energy);
        std::error_code ec;
        std::filesystem::create_directories(dir, ec);
        if (ec) throw InputError(dir.string(), "cannot create the folder: " + ec.message());
        writeSheet(c, scored, dir / (safeName(c.name) + ".png"));
    }
}

}  // namespace

int ValidityReport::passed() const {
    return static_cast<int>(std::count_if(checks.begin(), checks.end(),
                                          [](const ValidityCheck& c) { return c.passed; }));
}

double ValidityReport::share() const {
    return checks.empty() ? 0.0 : double(passed()) / double(checks.size());
}

std::pair<int, int> ValidityReport::kindPassed(const std::string& kind) const {
    int n = 0, ok = 0;
    for (const auto& c : checks)
        if (c.kind == kind) ++n, ok += c.passed;
    return {ok, n};
}

std::vector<ValidityReport> runValiditySuite(const ValiditySuite& suite,
                                             const std::vector<std::string>& energies,
                                             const ValidityOptions& options) {
    for (const auto& e : energies) (void)parseEnergy(e);
    std::map<std::string, std::unique_ptr<PreparedVolume>> volumes;
    for (const auto& c : suite.cases)
        if (!volumes.count(c.volume))
            volumes.emplace(c.volume, std::make_unique<PreparedVolume>(loadCaseVolume(c.volume)));
    std::vector<ValidityReport> reports;
    for (const auto& energy : energies) {
        ValidityReport report;
        report.energy = energy;
        for (const auto& c : suite.cases)
            runCase(c, *volumes.at(c.volume), energy, options, report);
        reports.push_back(std::move(report));
    }
    return reports;
}

std::string validitySummary(const std::vector<ValidityReport>& reports) {
    std::ostringstream o;
    for (const auto& r : reports) {
        o << r.energy << ": " << r.passed() << " / " << r.checks.size() << " checks ("
          << fixed(100.0 * r.share(), 1) << " %)";
        std::vector<std::string> kinds;
        for (const auto& c : r.checks)
            if (std::find(kinds.begin(), kinds.end(), c.kind) == kinds.end())
                kinds.push_back(c.kind);
        o << "  [";
        for (std::size_t i = 0; i < kinds.size(); ++i) {
            const auto [ok, n] = r.kindPassed(kinds[i]);
            o << (i ? ", " : "") << kinds[i] << " " << ok << "/" << n;
        }
        o << "]\n";
        for (const auto& c : r.checks)
            if (!c.passed) {
                o << "  FAIL " << c.caseName << ": " << c.label;
                if (c.why.rfind("energy refused", 0) == 0)
                    o << " (" << c.why << ")";
                else if (c.label.rfind("S(", 0) == 0)
                    o << " (S = " << fixed(c.left) << ")";
                else
                    o << " (E " << fixed(c.left) << " vs " << fixed(c.right) << "; " << c.detail
                      << ")";
                o << "\n";
            }
    }
    return o.str();
}

std::string validityJson(const std::vector<ValidityReport>& reports) {
    using nlohmann::json;
    json out = json::array();
    for (const auto& r : reports) {
        json checks = json::array();
        for (const auto& c : r.checks)
            checks.push_back({{"case", c.caseName},
                              {"kind", c.kind},
                              {"check", c.label},
                              {"why", c.why},
                              {"passed", c.passed},
                              {"detail", c.detail},
                              {"left", c.left},
                              {"right", c.right}});
        out.push_back({{"energy", r.energy},
                       {"passed", r.passed()},
                       {"checks", r.checks.size()},
                       {"share", r.share()},
                       {"results", checks}});
    }
    return out.dump(2) + "\n";
}

}  // namespace tfs
