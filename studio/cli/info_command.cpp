// `tfstudio-cli info VOLUME [--json]`: what a volume holds, before choosing a TF for it.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_common.h"
#include "tfs/io/dicom.h"

namespace tfs::cli {
namespace {

struct InfoArgs {
    std::string volume;
    bool json = false, phi = false;
    VolumeOptions volumeOptions;
};

std::string frameText(const Volume& v) {
    if (!v.orientationKnown) return "unknown (views take the volume axes as L, P, S)";
    // Each axis by the patient direction it points most along.
    static const char* const names[3][2] = {{"R", "L"}, {"A", "P"}, {"I", "S"}};
    std::string text;
    for (const auto& axis : v.axes) {
        int best = 0;
        for (int c = 1; c < 3; ++c)
            if (std::abs(axis[c]) > std::abs(axis[best])) best = c;
        text += names[best][axis[best] > 0 ? 1 : 0];
    }
    char numbers[160];
    std::snprintf(numbers, sizeof numbers,
                  " (axes in LPS: %.3g,%.3g,%.3g  %.3g,%.3g,%.3g  %.3g,%.3g,%.3g)",
                  v.axes[0][0] + 0.0, v.axes[0][1] + 0.0, v.axes[0][2] + 0.0, v.axes[1][0] + 0.0,
                  v.axes[1][1] + 0.0, v.axes[1][2] + 0.0, v.axes[2][0] + 0.0, v.axes[2][1] + 0.0,
                  v.axes[2][2] + 0.0);  // + 0.0: no "-0"
    return "voxel axes point " + text + numbers;
}

void printSeries(const std::vector<DicomSeriesInfo>& series) {
    if (series.size() < 2) return;
    std::printf("  series    %zu in the folder (--series UID|N picks one)\n", series.size());
    for (const auto& s : series)
        std::printf("    %d  %s  %s  %d slices  %dx%d  %s\n", s.number, s.uid.c_str(),
                    s.modality.c_str(), s.slices, s.columns, s.rows, s.description.c_str());
}

void printPatient(const PatientFields& p) {
    std::printf("  patient   name '%s'  id '%s'  birth date '%s'  accession '%s'\n", p.name.c_str(),
                p.id.c_str(), p.birthDate.c_str(), p.accessionNumber.c_str());
}

void printText(const Volume& v, const VolumeInfo& info) {
    std::printf("%s\n", v.source.c_str());
    std::printf("  dims      %d x %d x %d (%zu voxels)\n", info.dims[0], info.dims[1], info.dims[2],
                v.voxelCount());
    std::printf("  spacing   %.4g x %.4g x %.4g mm\n", info.spacing[0], info.spacing[1],
                info.spacing[2]);
    std::printf("  origin    %.4g, %.4g, %.4g mm\n", info.origin[0], info.origin[1],
                info.origin[2]);
    std::printf("  type      %s\n", toString(info.sourceType));
    std::printf("  frame     %s\n", frameText(v).c_str());
    std::printf("  range     %.6g .. %.6g   mean %.6g   sd %.6g\n", info.minValue, info.maxValue,
                info.mean, info.stddev);
    std::printf("  percentiles  1%% %.6g   25%% %.6g   50%% %.6g   75%% %.6g   99%% %.6g\n",
                info.percentiles[0], info.percentiles[1], info.percentiles[2], info.percentiles[3],
                info.percentiles[4]);
    // A log-scaled bar per histogram bin: peaks of small materials (bone) stay visible.
    std::size_t peak = 1;
    for (auto c : info.histogram) peak = std::max(peak, c);
    const double logPeak = std::log1p(double(peak));
    std::printf("  histogram (log count)\n");
    const double width = (info.maxValue - info.minValue) / double(info.histogram.size());
    for (std::size_t b = 0; b < info.histogram.size(); ++b) {
        const int bar = static_cast<int>(40.0 * std::log1p(double(info.histogram[b])) / logPeak);
        std::printf("  %10.5g %s %zu\n", info.minValue + b * width, std::string(bar, '#').c_str(),
                    info.histogram[b]);
    }
}

void printJson(const Volume& v, const VolumeInfo& info, const std::vector<DicomSeriesInfo>& series,
               const PatientFields* patient) {
    nlohmann::json j;
    if (!series.empty()) {
        auto& list = j["series"] = nlohmann::json::array();
        for (const auto& s : series)
            list.push_back({{"number", s.number},
                            {"uid", s.uid},
                            {"modality", s.modality},
                            {"description", s.description},
                            {"slices", s.slices},
                            {"size", {s.columns, s.rows}}});
    }
    if (patient)
        j["patient"] = {{"name", patient->name},
                        {"id", patient->id},
                        {"birth_date", patient->birthDate},
                        {"accession_number", patient->accessionNumber}};
    j["notices"] = v.notices;
    j["file"] = v.source;
    j["dims"] = info.dims;
    j["spacing"] = info.spacing;
    j["origin"] = info.origin;
    j["type"] = toString(info.sourceType);
    j["orientation_known"] = v.orientationKnown;
    j["axes"] = v.axes;
    j["min"] = info.minValue;
    j["max"] = info.maxValue;
    j["mean"] = info.mean;
    j["stddev"] = info.stddev;
    j["percentiles"] = {{"1", info.percentiles[0]},
                        {"25", info.percentiles[1]},
                        {"50", info.percentiles[2]},
                        {"75", info.percentiles[3]},
                        {"99", info.percentiles[4]}};
    j["histogram"] = {{"min", info.minValue}, {"max", info.maxValue}, {"counts", info.histogram}};
    std::cout << j.dump(2) << "\n";
}

}  // namespace

void addInfoCommand(CLI::App& app) {
    auto args = std::make_shared<InfoArgs>();
    CLI::App* sub = app.add_subcommand("info",
                                       "Print a volume's dims, spacing, type, value range "
                                       "and histogram");
    sub->add_option("volume", args->volume, "Volume file or DICOM folder")->required();
    sub->add_flag("--json", args->json, "Machine-readable output");
    sub->add_flag("--phi", args->phi,
                  "DICOM: also show the patient's name, ID, birth date and accession number "
                  "(never shown otherwise)");
    args->volumeOptions.add(*sub);
    sub->callback([args] {
        const bool dicom = !args->volumeOptions.raw.layout() && isDicomPath(args->volume);
        LoadOptions options;
        options.raw = args->volumeOptions.raw.layout();
        options.series = args->volumeOptions.series;
        const Volume v = loadVolume(args->volume, options);
        if (!args->json) printNotices(v);  // JSON carries them under "notices"
        const VolumeInfo info = describe(v, 32);
        const auto series = dicom ? listDicomSeries(args->volume) : std::vector<DicomSeriesInfo>{};
        PatientFields patient;
        if (args->phi && dicom)
            patient = readPatientFields(args->volume, args->volumeOptions.series);
        if (args->json) {
            printJson(v, info, series, args->phi && dicom ? &patient : nullptr);
        } else {
            printText(v, info);
            printSeries(series);
            if (args->phi && dicom) printPatient(patient);
        }
    });
}

}  // namespace tfs::cli
