#include "dicom_scan.h"

#include <gdcmAttribute.h>
#include <gdcmReader.h>
#include <gdcmTrace.h>
#include <gdcmTransferSyntax.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "dicom_structure.h"
#include "raw_data.h"
#include "tfs/core/error.h"

namespace tfs::io_detail {

namespace fs = std::filesystem;

namespace {

constexpr int kMaxDepth = 8;

std::string text(const gdcm::DataSet& ds, const gdcm::Tag& tag) {
    if (!ds.FindDataElement(tag)) return {};
    const gdcm::ByteValue* bv = ds.GetDataElement(tag).GetByteValue();
    if (!bv) return {};
    std::string s(bv->GetPointer(), bv->GetLength());
    while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
    const auto first = s.find_first_not_of(' ');
    return first == std::string::npos ? std::string() : s.substr(first);
}

std::vector<double> numbers(const std::string& s) {
    std::vector<double> out;
    std::stringstream in(s);
    for (std::string part; std::getline(in, part, '\\');) {
        char* end = nullptr;
        const double v = std::strtod(part.c_str(), &end);
        if (end == part.c_str()) return {};
        out.push_back(v);
    }
    return out;
}

int integer(const std::string& s, int fallback) {
    const auto v = numbers(s);
    return v.empty() ? fallback : static_cast<int>(v[0]);
}

template <std::uint16_t G, std::uint16_t E>
int unsignedShort(const gdcm::DataSet& ds) {
    const gdcm::Tag tag(G, E);
    if (!ds.FindDataElement(tag) || ds.GetDataElement(tag).IsEmpty()) return 0;
    gdcm::Attribute<G, E> a;
    a.SetFromDataElement(ds.GetDataElement(tag));
    return static_cast<int>(a.GetValue());
}

void checkEntries(const fs::path& folder, const std::string& file, int depth,
                  std::vector<fs::path>& found) {
    std::error_code ec;
    std::vector<fs::path> entries;
    for (const auto& entry : fs::directory_iterator(folder, ec)) entries.push_back(entry.path());
    std::sort(entries.begin(), entries.end());
    for (const auto& path : entries) {
        const auto link = fs::symlink_status(path, ec);
        const auto target = fs::status(path, ec);
        const std::string name = fs::relative(path, file, ec).string();
        if (fs::is_directory(target)) {
            if (depth < kMaxDepth && !fs::is_symlink(link))
                checkEntries(path, file, depth + 1, found);
            continue;
        }
        if (!fs::is_regular_file(target))
            throw InputError(file, "folder holds " + name +
                                       (fs::is_symlink(link)
                                            ? ", a link to something that is not a regular file"
                                            : ", which is not a regular file (a pipe or device); "
                                              "a DICOM folder must hold files only"));
        found.push_back(path);
    }
}

}  // namespace

void silenceGdcm() {
    static std::once_flag once;
    std::call_once(once, [] {
        gdcm::Trace::SetDebug(false);
        gdcm::Trace::SetWarning(false);
        gdcm::Trace::SetError(false);
    });
}

std::string metaTransferSyntax(const fs::path& path) { return metaElement(path, 0x0010); }

std::string metaElement(const fs::path& path, unsigned wanted) {
    std::ifstream in(path, std::ios::binary);
    std::vector<unsigned char> b(4096);
    in.read(reinterpret_cast<char*>(b.data()), static_cast<std::streamsize>(b.size()));
    b.resize(static_cast<std::size_t>(in.gcount()));
    if (b.size() < 132 || std::string(b.begin() + 128, b.begin() + 132) != "DICM") return {};
    // The meta header: explicit VR little endian elements of group 0002.
    std::size_t p = 132;
    while (p + 8 <= b.size() && b[p] == 0x02 && b[p + 1] == 0x00) {
        const unsigned element = b[p + 2] | b[p + 3] << 8;
        const std::string vr(b.begin() + p + 4, b.begin() + p + 6);
        std::size_t length = 0, start = 0;
        if (vr == "OB" || vr == "OW" || vr == "UN" || vr == "SQ" || vr == "UT") {
            if (p + 12 > b.size()) break;
            length = b[p + 8] | b[p + 9] << 8 | b[p + 10] << 16 | std::size_t(b[p + 11]) << 24;
            start = p + 12;
        } else {
            length = b[p + 6] | b[p + 7] << 8;
            start = p + 8;
        }
        if (start + length > b.size()) break;
        if (element == wanted) {
            std::string uid(b.begin() + start, b.begin() + start + length);
            while (!uid.empty() && (uid.back() == '\0' || uid.back() == ' ')) uid.pop_back();
            return uid;
        }
        p = start + length;
    }
    return {};
}

HeaderResult readDicomHeader(const fs::path& path, DicomFile& out) {
    silenceGdcm();
    gdcm::Reader reader;
    reader.SetFileName(path.c_str());
    try {
        if (!reader.ReadUpToTag(gdcm::Tag(0x7fe0, 0x0010))) return HeaderResult::Unreadable;
    } catch (const std::exception&) {
        return HeaderResult::Unreadable;
    }
    const gdcm::File& f = reader.GetFile();
    const gdcm::DataSet& ds = f.GetDataSet();
    out = DicomFile{};
    out.path = path;
    out.rows = unsignedShort<0x0028, 0x0010>(ds);
    out.columns = unsignedShort<0x0028, 0x0011>(ds);
    out.bitsAllocated = unsignedShort<0x0028, 0x0100>(ds);
    out.seriesUid = text(ds, gdcm::Tag(0x0020, 0x000e));
    if (out.rows < 1 || out.columns < 1) return HeaderResult::NotAnImage;  // DICOMDIR, reports
    out.description = text(ds, gdcm::Tag(0x0008, 0x103e));
    out.modality = text(ds, gdcm::Tag(0x0008, 0x0060));
    out.seriesNumber = integer(text(ds, gdcm::Tag(0x0020, 0x0011)), 0);
    out.instance = integer(text(ds, gdcm::Tag(0x0020, 0x0013)), 0);
    out.frames = std::max(1, integer(text(ds, gdcm::Tag(0x0028, 0x0008)), 1));
    out.transferSyntax = text(f.GetHeader(), gdcm::Tag(0x0002, 0x0010));
    out.knownSyntax =
        out.transferSyntax.empty() ||
        gdcm::TransferSyntax::GetTSType(out.transferSyntax.c_str()) != gdcm::TransferSyntax::TS_END;
    const auto ipp = numbers(text(ds, gdcm::Tag(0x0020, 0x0032)));
    if (ipp.size() == 3) {
        out.hasPosition = true;
        std::copy(ipp.begin(), ipp.end(), out.position.begin());
    }
    const auto iop = numbers(text(ds, gdcm::Tag(0x0020, 0x0037)));
    if (iop.size() == 6) {
        out.hasOrientation = true;
        std::copy(iop.begin(), iop.end(), out.orientation.begin());
    }
    return HeaderResult::Image;
}

std::vector<DicomSeriesFiles> scanDicomFolder(const fs::path& folder, const std::string& file) {
    std::vector<fs::path> paths;
    checkEntries(folder, file, 0, paths);
    std::error_code ec;
    std::map<std::string, DicomSeriesFiles> byUid;
    // Files without an image: series UID or SOP class (from the meta header), name.
    std::vector<std::array<std::string, 3>> imageless;
    std::string unreadable;  // the first *.dcm file that is not DICOM GDCM reads
    for (const auto& path : paths) {
        const std::string name = fs::relative(path, folder, ec).string();
        // Before GDCM, which aborts the process on a file cut inside an element.
        if (const std::string problem = dicomStructureProblem(path); !problem.empty())
            throw InputError(file, name + ": DICOM file is truncated or corrupt (" + problem + ")");
        DicomFile header;
        const HeaderResult got = readDicomHeader(path, header);
        if (got == HeaderResult::NotAnImage) {
            imageless.push_back({header.seriesUid, metaElement(path, 0x0002), name});
            continue;
        }
        if (got == HeaderResult::Unreadable) {
            // A file marked as DICOM that GDCM cannot parse is a broken slice, not a stranger.
            const std::string ts = metaTransferSyntax(path);
            if (!ts.empty() &&
                gdcm::TransferSyntax::GetTSType(ts.c_str()) == gdcm::TransferSyntax::TS_END)
                throw InputError(file, name + ": unknown DICOM transfer syntax " + ts +
                                           " (not one GDCM decodes)");
            if (!ts.empty())
                throw InputError(file, name +
                                           ": DICOM file GDCM cannot parse (truncated or "
                                           "corrupt?)");
            std::string lower = path.extension().string();
            std::transform(lower.begin(), lower.end(), lower.begin(),
                           [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
            if (lower == ".dcm" && unreadable.empty()) unreadable = name;
            continue;
        }
        auto& series = byUid[header.seriesUid];
        series.files.push_back(std::move(header));
    }
    if (byUid.empty()) throw InputError(file, "folder holds no readable DICOM image files");
    // Among readable slices, one named as DICOM that is not is a damaged slice.
    if (!unreadable.empty())
        throw InputError(file, unreadable +
                                   ": named as DICOM but not a DICOM file GDCM can read "
                                   "(corrupt?)");
    // A file of an image series, or of the images' SOP class, that holds no image lost it (cut
    // at an element's end); a DICOMDIR or a report is of another class.
    std::set<std::string> imageClasses;
    for (const auto& [uid, series] : byUid)
        for (const DicomFile& f : series.files) imageClasses.insert(metaElement(f.path, 0x0002));
    imageClasses.erase("");
    for (const auto& [uid, sopClass, name] : imageless)
        if ((!uid.empty() && byUid.count(uid)) || imageClasses.count(sopClass))
            throw InputError(file, name +
                                       ": DICOM file of an image series without image "
                                       "attributes or pixels (truncated or corrupt?)");
    std::vector<DicomSeriesFiles> out;
    for (auto& [uid, series] : byUid) {
        const DicomFile& first = series.files.front();
        series.info.uid = uid;
        series.info.description = first.description;
        series.info.modality = first.modality;
        series.info.rows = first.rows;
        series.info.columns = first.columns;
        for (const auto& f : series.files) series.info.slices += f.frames;
        out.push_back(std::move(series));
    }
    std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
        return a.files.front().seriesNumber < b.files.front().seriesNumber;
    });
    for (std::size_t i = 0; i < out.size(); ++i) out[i].info.number = static_cast<int>(i + 1);
    return out;
}

}  // namespace tfs::io_detail

namespace tfs {

namespace fs = std::filesystem;

namespace {

fs::path folderOf(const fs::path& path) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) return path;
    return path.has_parent_path() ? path.parent_path() : fs::path(".");
}

}  // namespace

std::vector<DicomSeriesInfo> listDicomSeries(const fs::path& folder) {
    const std::string file = io_detail::displayName(folder);
    std::error_code ec;
    if (!fs::exists(folder, ec)) throw InputError(file, "file not found");
    std::vector<DicomSeriesInfo> out;
    for (auto& s : io_detail::scanDicomFolder(folderOf(folder), file)) out.push_back(s.info);
    return out;
}

const DicomSeriesInfo& selectDicomSeries(const std::vector<DicomSeriesInfo>& series,
                                         const std::string& selector, const std::string& folder) {
    if (selector.empty()) {
        const DicomSeriesInfo* best = &series.front();
        for (const auto& s : series)
            if (s.slices > best->slices) best = &s;
        return *best;
    }
    for (const auto& s : series)
        if (s.uid == selector) return s;
    if (selector.find_first_not_of("0123456789") == std::string::npos && selector.size() < 9) {
        const int n = std::stoi(selector);
        if (n >= 1 && n <= static_cast<int>(series.size())) return series[n - 1];
    }
    throw InputError(folder, "no DICOM series '" + selector + "' (the folder holds " +
                                 std::to_string(series.size()) + "; give a UID or a number 1.." +
                                 std::to_string(series.size()) + ", see `tfstudio-cli info`)");
}

PatientFields readPatientFields(const fs::path& folder, const std::string& selector) {
    const std::string file = io_detail::displayName(folder);
    const auto scanned = io_detail::scanDicomFolder(folderOf(folder), file);
    std::vector<DicomSeriesInfo> infos;
    for (const auto& s : scanned) infos.push_back(s.info);
    const auto& chosen = selectDicomSeries(infos, selector, file);
    gdcm::Reader reader;
    reader.SetFileName(scanned[chosen.number - 1].files.front().path.c_str());
    PatientFields p;
    if (!reader.ReadUpToTag(gdcm::Tag(0x7fe0, 0x0010))) return p;
    const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
    p.name = io_detail::text(ds, gdcm::Tag(0x0010, 0x0010));
    p.id = io_detail::text(ds, gdcm::Tag(0x0010, 0x0020));
    p.birthDate = io_detail::text(ds, gdcm::Tag(0x0010, 0x0030));
    p.accessionNumber = io_detail::text(ds, gdcm::Tag(0x0008, 0x0050));
    return p;
}

bool isDicomPath(const fs::path& path) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) return true;
    std::string name = path.filename().string();
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (name == "dicomdir" || (name.size() > 4 && name.compare(name.size() - 4, 4, ".dcm") == 0))
        return true;
    if (!fs::is_regular_file(path, ec)) return false;
    std::ifstream in(path, std::ios::binary);
    char head[132] = {};
    in.read(head, sizeof head);
    return in.gcount() == 132 && std::string(head + 128, 4) == "DICM";
}

}  // namespace tfs
