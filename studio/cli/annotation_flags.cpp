#include "annotation_flags.h"

#include <cstdio>
#include <sstream>

#include "cli_common.h"
#include "tfs/core/error.h"
#include "tfs/io/dicom.h"

namespace tfs::cli {
namespace {

const char* const kFields[] = {"name", "id", "birthdate", "accession"};

std::vector<std::string> fieldNames(const std::string& list) {
    std::vector<std::string> out;
    std::stringstream ss(list);
    for (std::string f; std::getline(ss, f, ',');) {
        bool known = false;
        for (const char* k : kFields) known = known || f == k;
        if (!known)
            throw InputError("--burn-in", "unknown field '" + f +
                                              "' (expected name, id, birthdate or accession, "
                                              "comma-separated)");
        out.push_back(f);
    }
    return out;
}

// DICOM's person name "Family^Given^Middle^Prefix^Suffix" as people write it.
std::string personName(const std::string& pn) {
    std::vector<std::string> parts;
    std::stringstream ss(pn);
    for (std::string p; std::getline(ss, p, '^');) parts.push_back(p);
    if (parts.size() < 2) return pn;
    std::string given;
    for (std::size_t i = 1; i < parts.size(); ++i)
        if (!parts[i].empty()) given += (given.empty() ? "" : " ") + parts[i];
    return given.empty() ? parts[0] : parts[0] + ", " + given;
}

// DICOM's DA "YYYYMMDD" as ISO 8601.
std::string date(const std::string& da) {
    if (da.size() != 8 || da.find_first_not_of("0123456789") != std::string::npos) return da;
    return da.substr(0, 4) + "-" + da.substr(4, 2) + "-" + da.substr(6, 2);
}

std::string orNone(const std::string& s) { return s.empty() ? "(none)" : s; }

}  // namespace

void AnnotationFlags::add(CLI::App& sub) {
    sub.add_flag("--orientation-marker", orientationMarker,
                 "Patient direction letters (A P L R S I) at the image edges");
    sub.add_flag("--scale-bar", scaleBar, "A scale bar in mm (orthographic views only)");
    sub.add_option("--burn-in", burnIn,
                   "Draw these patient fields from the DICOM on the image: name, id, birthdate, "
                   "accession (comma-separated; never drawn without this flag)");
}

void AnnotationFlags::check() const {
    if (!burnIn.empty()) (void)fieldNames(burnIn);
}

Annotations AnnotationFlags::annotations(const std::filesystem::path& volume,
                                         const std::string& series) const {
    Annotations a;
    a.orientationMarker = orientationMarker;
    a.scaleBar = scaleBar;
    const std::vector<std::string> fields =
        burnIn.empty() ? std::vector<std::string>{} : fieldNames(burnIn);
    if (fields.empty()) return a;
    if (!isDicomPath(volume))
        throw InputError("--burn-in",
                         volume.string() + " is not DICOM: it holds no patient fields to draw");
    const PatientFields p = readPatientFields(volume, series);
    for (const std::string& f : fields) {
        if (f == "name") a.burnIn.push_back("Name: " + orNone(personName(p.name)));
        if (f == "id") a.burnIn.push_back("ID: " + orNone(p.id));
        if (f == "birthdate") a.burnIn.push_back("Born: " + orNone(date(p.birthDate)));
        if (f == "accession") a.burnIn.push_back("Accession: " + orNone(p.accessionNumber));
    }
    return a;
}

void AnnotationFlags::printNotices(const Volume& volume, const std::vector<Camera>& cameras,
                                   const Annotations& annotations) {
    cli::printNotices(annotationNotices(volume, cameras, annotations));
}

std::vector<std::string> AnnotationFlags::args() const {
    std::vector<std::string> a;
    if (orientationMarker) a.emplace_back("--orientation-marker");
    if (scaleBar) a.emplace_back("--scale-bar");
    if (!burnIn.empty()) a.insert(a.end(), {"--burn-in", burnIn});
    return a;
}

}  // namespace tfs::cli
