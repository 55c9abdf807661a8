// A DICOM series through GDCM: every transfer syntax GDCM decodes, several series per folder,
// single files and multi-frame images; geometry regularised by stackToVolume.
#include <gdcmImage.h>
#include <gdcmImageReader.h>
#include <gdcmPhotometricInterpretation.h>
#include <gdcmPixelFormat.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "dicom_check.h"
#include "dicom_geometry.h"
#include "dicom_scan.h"
#include "raw_data.h"
#include "readers.h"
#include "tfs/core/error.h"

namespace tfs::io_detail {

namespace fs = std::filesystem;

namespace {

template <class T>
void convert(const char* bytes, std::size_t count, std::vector<float>& out, int bitsStored,
             bool isSigned) {
    out.resize(count);
    for (std::size_t p = 0; p < count; ++p) {
        T v;
        std::memcpy(&v, bytes + p * sizeof(T), sizeof(T));
        auto wide = static_cast<std::int64_t>(v);
        if constexpr (std::is_integral_v<T>) {
            // Keep the stored bits only (overlays may sit above them), sign-extended.
            if (bitsStored > 0 && bitsStored < int(8 * sizeof(T))) {
                const std::int64_t mask = (std::int64_t(1) << bitsStored) - 1;
                wide &= mask;
                if (isSigned && (wide >> (bitsStored - 1)) & 1) wide -= mask + 1;
            }
            out[p] = static_cast<float>(wide);
        } else {
            out[p] = static_cast<float>(v);
        }
    }
}

struct Decoded {
    std::vector<std::vector<float>> frames;  ///< stored values, rows x columns each
    double slope = 1.0, intercept = 0.0;
    int bitsAllocated = 16;
    bool isSigned = false, isFloat = false;
    double spacing[3] = {1, 1, 1};
    double origin[3] = {0, 0, 0};
    double cosines[6] = {1, 0, 0, 0, 1, 0};
};

std::string syntaxName(const DicomFile& f) {
    const auto ts = gdcm::TransferSyntax::GetTSType(f.transferSyntax.c_str());
    return ts == gdcm::TransferSyntax::TS_END ? f.transferSyntax
                                              : std::string(gdcm::TransferSyntax::GetTSString(ts));
}

Decoded decode(const DicomFile& f, const std::string& folder) {
    const std::string name = f.path.filename().string();
    if (!f.knownSyntax)
        throw InputError(folder, name + ": unknown DICOM transfer syntax " + f.transferSyntax +
                                     " (not one GDCM decodes)");
    const auto ts = gdcm::TransferSyntax::GetTSType(f.transferSyntax.c_str());
    const bool uncompressed = f.transferSyntax.empty() ||
                              ts == gdcm::TransferSyntax::ImplicitVRLittleEndian ||
                              ts == gdcm::TransferSyntax::ExplicitVRLittleEndian;
    if (uncompressed && f.bitsAllocated >= 8)
        checkDicomPixelData(
            f.path, std::size_t(f.rows) * f.columns * (f.bitsAllocated / 8) * f.frames, folder);
    const bool encapsulated = !uncompressed && ts != gdcm::TransferSyntax::ExplicitVRBigEndian &&
                              ts != gdcm::TransferSyntax::DeflatedExplicitVRLittleEndian &&
                              ts != gdcm::TransferSyntax::ImplicitVRBigEndianPrivateGE;
    if (encapsulated) checkEncapsulatedPixelData(f.path, folder);
    gdcm::ImageReader reader;
    reader.SetFileName(f.path.c_str());
    bool read = false;
    try {
        read = reader.Read();
    } catch (const std::exception&) {
        read = false;
    }
    if (!read)
        throw InputError(folder, name + ": GDCM cannot read the DICOM image (" + syntaxName(f) +
                                     "; truncated or corrupt file?)");
    const gdcm::Image& image = reader.GetImage();
    const gdcm::PixelFormat& pf = image.GetPixelFormat();
    if (pf.GetSamplesPerPixel() != 1)
        throw InputError(folder, name + ": holds " + std::to_string(pf.GetSamplesPerPixel()) +
                                     "-component (colour) DICOM images; only scalar volumes are "
                                     "supported");
    const unsigned* dims = image.GetDimensions();
    const unsigned frames = image.GetNumberOfDimensions() > 2 ? dims[2] : 1;
    if (int(dims[0]) != f.columns || int(dims[1]) != f.rows)
        throw InputError(folder, name + ": image size disagrees with its header");
    Decoded d;
    d.bitsAllocated = pf.GetBitsAllocated();
    d.isSigned = pf.GetPixelRepresentation() == 1;
    const std::size_t plane = std::size_t(dims[0]) * dims[1];
    const std::size_t bytesPerPixel = pf.GetPixelSize();
    const unsigned long length = image.GetBufferLength();
    if (length < plane * bytesPerPixel * frames)
        throw InputError(folder, name + ": DICOM pixel data holds " + std::to_string(length) +
                                     " bytes, rows x columns need " +
                                     std::to_string(plane * bytesPerPixel * frames));
    std::vector<char> buffer(length);
    if (!image.GetBuffer(buffer.data()))
        throw InputError(folder, name + ": GDCM cannot decode the pixel data (" + syntaxName(f) +
                                     "; truncated or corrupt?)");
    const int stored = pf.GetBitsStored();
    for (unsigned k = 0; k < frames; ++k) {
        const char* p = buffer.data() + k * plane * bytesPerPixel;
        std::vector<float> values;
        switch (pf.GetScalarType()) {
            case gdcm::PixelFormat::UINT8:
                convert<std::uint8_t>(p, plane, values, stored, false);
                break;
            case gdcm::PixelFormat::INT8:
                convert<std::int8_t>(p, plane, values, stored, true);
                break;
            case gdcm::PixelFormat::UINT12:
            case gdcm::PixelFormat::UINT16:
                convert<std::uint16_t>(p, plane, values, stored, false);
                break;
            case gdcm::PixelFormat::INT12:
            case gdcm::PixelFormat::INT16:
                convert<std::int16_t>(p, plane, values, stored, true);
                break;
            case gdcm::PixelFormat::UINT32:
                convert<std::uint32_t>(p, plane, values, stored, false);
                break;
            case gdcm::PixelFormat::INT32:
                convert<std::int32_t>(p, plane, values, stored, true);
                break;
            case gdcm::PixelFormat::FLOAT32:
                d.isFloat = true;
                convert<float>(p, plane, values, 0, true);
                break;
            case gdcm::PixelFormat::FLOAT64:
                d.isFloat = true;
                convert<double>(p, plane, values, 0, true);
                break;
            default:
                throw InputError(folder, name + ": DICOM pixels of type " +
                                             pf.GetScalarTypeAsString() + " are not supported");
        }
        d.frames.push_back(std::move(values));
    }
    d.slope = image.GetSlope();
    d.intercept = image.GetIntercept();
    // GDCM applies the modality LUT only for some SOP classes; read the tags of the others.
    const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
    auto number = [&](std::uint16_t e, double fallback) {
        const gdcm::Tag tag(0x0028, e);
        if (!ds.FindDataElement(tag)) return fallback;
        const gdcm::ByteValue* bv = ds.GetDataElement(tag).GetByteValue();
        if (!bv) return fallback;
        const std::string s(bv->GetPointer(), bv->GetLength());
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        return end == s.c_str() || !std::isfinite(v) ? fallback : v;
    };
    d.intercept = number(0x1052, d.intercept);
    d.slope = number(0x1053, d.slope);
    if (d.slope == 0.0) d.slope = 1.0;
    for (int a = 0; a < 3; ++a) {
        d.spacing[a] = image.GetSpacing(a);
        d.origin[a] = image.GetOrigin(a);
    }
    for (int a = 0; a < 6; ++a) d.cosines[a] = image.GetDirectionCosines(a);
    return d;
}

bool integral(double v) { return std::abs(v - std::round(v)) < 1e-9; }

}  // namespace

Volume readDicomSeries(const fs::path& path, const std::string& selector) {
    const std::string file = displayName(path);
    std::error_code ec;
    const bool isFolder = fs::is_directory(path, ec);
    const fs::path folder =
        isFolder ? path : (path.has_parent_path() ? path.parent_path() : fs::path("."));
    std::string wanted = selector;
    if (!isFolder && wanted.empty() && lowerCase(path.filename().string()) != "dicomdir") {
        DicomFile own;
        if (readDicomHeader(path, own) != HeaderResult::Image)
            throw InputError(file, "is not a DICOM image file GDCM can read");
        wanted = own.seriesUid;
    }
    auto scanned = scanDicomFolder(folder, isFolder ? file : displayName(folder));
    std::vector<DicomSeriesInfo> infos;
    for (const auto& s : scanned) infos.push_back(s.info);
    const DicomSeriesInfo& chosen = selectDicomSeries(infos, wanted, file);
    const DicomSeriesFiles& series = scanned[chosen.number - 1];

    Volume volume;
    std::vector<std::string> notices;
    if (scanned.size() > 1 && selector.empty() && isFolder)
        notices.push_back(file + ": folder holds " + std::to_string(scanned.size()) +
                          " DICOM series; reading the largest, number " +
                          std::to_string(chosen.number) + " (" + chosen.modality + ", " +
                          std::to_string(chosen.slices) + " slices" +
                          (chosen.description.empty() ? "" : ", '" + chosen.description + "'") +
                          "); choose another with --series UID|N");

    SliceStack stack;
    const DicomFile& first = series.files.front();
    stack.columns = first.columns;
    stack.rows = first.rows;
    bool anyFloat = false, rescaleIntegral = true, identity = true, anySigned = false;
    int bits = 0;
    for (const DicomFile& f : series.files) {
        if (f.rows != stack.rows || f.columns != stack.columns)
            throw InputError(file, f.path.filename().string() + ": DICOM image of " +
                                       std::to_string(f.columns) + "x" + std::to_string(f.rows) +
                                       " pixels in a series of " + std::to_string(stack.columns) +
                                       "x" + std::to_string(stack.rows));
        Decoded d = decode(f, file);
        anyFloat = anyFloat || d.isFloat;
        anySigned = anySigned || d.isSigned;
        bits = std::max(bits, d.bitsAllocated);
        rescaleIntegral = rescaleIntegral && integral(d.slope) && integral(d.intercept);
        identity = identity && d.slope == 1.0 && d.intercept == 0.0;
        if (&f == &first) {
            stack.columnSpacing = d.spacing[0];
            stack.rowSpacing = d.spacing[1];
            stack.orientationKnown = f.hasOrientation || d.frames.size() > 1;
            for (int c = 0; c < 3; ++c) {
                stack.row[c] = f.hasOrientation ? f.orientation[c] : d.cosines[c];
                stack.column[c] = f.hasOrientation ? f.orientation[3 + c] : d.cosines[3 + c];
            }
        }
        const std::array<double, 3> normal = {
            stack.row[1] * stack.column[2] - stack.row[2] * stack.column[1],
            stack.row[2] * stack.column[0] - stack.row[0] * stack.column[2],
            stack.row[0] * stack.column[1] - stack.row[1] * stack.column[0]};
        for (std::size_t k = 0; k < d.frames.size(); ++k) {
            StackSlice s;
            s.name = f.path.filename().string();
            if (d.frames.size() > 1) s.name += " frame " + std::to_string(k + 1);
            const bool positioned = f.hasPosition || d.frames.size() > 1;
            for (int c = 0; c < 3; ++c)
                s.position[c] = positioned ? (f.hasPosition && d.frames.size() == 1 ? f.position[c]
                                                                                    : d.origin[c]) +
                                                 k * d.spacing[2] * normal[c]
                                           : f.instance * normal[c];
            s.values = std::move(d.frames[k]);
            for (float& v : s.values) v = static_cast<float>(v * d.slope + d.intercept);
            stack.slices.push_back(std::move(s));
        }
    }
    if (!first.hasPosition && series.files.size() > 1)
        notices.push_back(file +
                          ": DICOM slices carry no ImagePositionPatient; stacked by instance "
                          "number, 1 mm apart");
    volume = stackToVolume(std::move(stack), file);
    notices.insert(notices.end(), volume.notices.begin(), volume.notices.end());
    volume.notices = std::move(notices);
    volume.modality = chosen.modality;

    // The type the values have after the rescale, as a viewer would call it.
    if (anyFloat || !rescaleIntegral) {
        volume.sourceType = ScalarType::Float32;
    } else if (identity) {
        volume.sourceType = bits <= 8    ? (anySigned ? ScalarType::Int8 : ScalarType::UInt8)
                            : bits <= 16 ? (anySigned ? ScalarType::Int16 : ScalarType::UInt16)
                                         : (anySigned ? ScalarType::Int32 : ScalarType::UInt32);
    } else {
        float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
        for (float v : volume.data) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        volume.sourceType = lo >= -32768 && hi <= 32767 ? ScalarType::Int16
                            : lo >= 0 && hi <= 65535    ? ScalarType::UInt16
                                                        : ScalarType::Int32;
    }
    return volume;
}

}  // namespace tfs::io_detail
