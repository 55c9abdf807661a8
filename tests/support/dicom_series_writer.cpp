#include "dicom_series_writer.h"

#include <gdcmAttribute.h>
#include <gdcmImage.h>
#include <gdcmImageChangeTransferSyntax.h>
#include <gdcmImageWriter.h>
#include <gdcmReader.h>
#include <gdcmTrace.h>
#include <gdcmWriter.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "test_paths.h"
#include "tfs/io/volume_io.h"

namespace tfs::test {

namespace {

gdcm::TransferSyntax syntaxOf(DicomSyntax s) {
    switch (s) {
        case DicomSyntax::ExplicitLittle:
            return gdcm::TransferSyntax::ExplicitVRLittleEndian;
        case DicomSyntax::ImplicitLittle:
            return gdcm::TransferSyntax::ImplicitVRLittleEndian;
        case DicomSyntax::ExplicitBig:
            return gdcm::TransferSyntax::ExplicitVRBigEndian;
        case DicomSyntax::Deflated:
            return gdcm::TransferSyntax::DeflatedExplicitVRLittleEndian;
        case DicomSyntax::JpegLossless:
            return gdcm::TransferSyntax::JPEGLosslessProcess14_1;
        case DicomSyntax::JpegLs:
            return gdcm::TransferSyntax::JPEGLSLossless;
        case DicomSyntax::Jpeg2000Lossless:
            return gdcm::TransferSyntax::JPEG2000Lossless;
        case DicomSyntax::Rle:
            return gdcm::TransferSyntax::RLELossless;
    }
    return gdcm::TransferSyntax::ExplicitVRLittleEndian;
}

// A text element (its VR from the dictionary, as GDCM writes it), padded to an even length.
void put(gdcm::DataSet& ds, std::uint16_t group, std::uint16_t element, gdcm::VR vr,
         std::string value) {
    if (value.size() % 2) value.push_back(vr == gdcm::VR::UI ? '\0' : ' ');
    gdcm::DataElement de(gdcm::Tag(group, element));
    de.SetVR(vr);
    de.SetByteValue(value.data(), static_cast<std::uint32_t>(value.size()));
    ds.Replace(de);
}

}  // namespace

void writeDicomSeries(const std::filesystem::path& dir, const DicomSeriesSpec& spec,
                      const Field& field) {
    gdcm::Trace::SetWarning(false);
    gdcm::Trace::SetError(false);
    std::filesystem::create_directories(dir);
    const double t = spec.tiltDegrees * std::numbers::pi / 180.0;
    const std::array<double, 3> row{1, 0, 0}, column{0, std::cos(t), std::sin(t)};
    for (std::size_t k = 0; k < spec.depths.size(); ++k) {
        std::array<double, 3> ipp = spec.origin;
        ipp[2] += spec.depths[k];
        std::vector<std::int16_t> pixels(std::size_t(spec.columns) * spec.rows);
        for (int j = 0; j < spec.rows; ++j)
            for (int i = 0; i < spec.columns; ++i) {
                std::array<double, 3> p;
                for (int c = 0; c < 3; ++c)
                    p[c] =
                        ipp[c] + i * spec.pixelSpacing * row[c] + j * spec.pixelSpacing * column[c];
                const double stored = std::round((field(p) - spec.intercept) / spec.slope);
                pixels[std::size_t(j) * spec.columns + i] =
                    static_cast<std::int16_t>(std::clamp(stored, -32768.0, 32767.0));
            }
        gdcm::ImageWriter writer;
        gdcm::Image& image = writer.GetImage();
        image.SetNumberOfDimensions(2);
        image.SetDimension(0, static_cast<unsigned>(spec.columns));
        image.SetDimension(1, static_cast<unsigned>(spec.rows));
        image.SetPixelFormat(gdcm::PixelFormat::INT16);
        image.SetPhotometricInterpretation(gdcm::PhotometricInterpretation::MONOCHROME2);
        image.SetSpacing(0, spec.pixelSpacing);
        image.SetSpacing(1, spec.pixelSpacing);
        image.SetOrigin(ipp.data());
        const double cosines[6] = {row[0], row[1], row[2], column[0], column[1], column[2]};
        image.SetDirectionCosines(cosines);
        image.SetSlope(spec.slope);
        image.SetIntercept(spec.intercept);
        gdcm::DataElement pixelData(gdcm::Tag(0x7fe0, 0x0010));
        pixelData.SetByteValue(reinterpret_cast<const char*>(pixels.data()),
                               static_cast<std::uint32_t>(pixels.size() * 2));
        image.SetDataElement(pixelData);
        image.SetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
        const gdcm::TransferSyntax target = syntaxOf(spec.syntax);
        gdcm::ImageChangeTransferSyntax change;
        if (target != gdcm::TransferSyntax::ExplicitVRLittleEndian) {
            change.SetTransferSyntax(target);
            change.SetInput(image);
            if (!change.Change()) throw std::runtime_error("GDCM cannot encode the test slice");
            writer.SetImage(change.GetOutput());
        }
        gdcm::DataSet& ds = writer.GetFile().GetDataSet();
        put(ds, 0x0008, 0x0016, gdcm::VR::UI, "1.2.840.10008.5.1.4.1.1.2");  // CT Image Storage
        put(ds, 0x0008, 0x0018, gdcm::VR::UI, spec.seriesUid + "." + std::to_string(k + 1));
        put(ds, 0x0008, 0x0060, gdcm::VR::CS, spec.modality);
        put(ds, 0x0008, 0x103e, gdcm::VR::LO, spec.description);
        put(ds, 0x0008, 0x0050, gdcm::VR::SH, spec.accession);
        put(ds, 0x0010, 0x0010, gdcm::VR::PN, spec.patientName);
        put(ds, 0x0010, 0x0020, gdcm::VR::LO, spec.patientId);
        put(ds, 0x0010, 0x0030, gdcm::VR::DA, spec.birthDate);
        put(ds, 0x0020, 0x000d, gdcm::VR::UI, "1.2.826.0.1.3680043.2.1125.70.0");
        put(ds, 0x0020, 0x000e, gdcm::VR::UI, spec.seriesUid);
        put(ds, 0x0020, 0x0011, gdcm::VR::IS, std::to_string(spec.seriesNumber));
        put(ds, 0x0020, 0x0013, gdcm::VR::IS, std::to_string(k + 1));
        char thickness[32];
        std::snprintf(thickness, sizeof thickness, "%g", spec.pixelSpacing);
        put(ds, 0x0018, 0x0050, gdcm::VR::DS, thickness);
        char tilt[32];
        std::snprintf(tilt, sizeof tilt, "%g", spec.tiltDegrees);
        put(ds, 0x0018, 0x1120, gdcm::VR::DS, tilt);
        char name[32];
        std::snprintf(name, sizeof name, "slice-%03zu.dcm", k);
        const auto path = dir / (k < spec.names.size() ? spec.names[k] : std::string(name));
        writer.SetFileName(path.c_str());
        if (!writer.Write()) throw std::runtime_error("GDCM cannot write " + path.string());
        // GDCM writes a 2-D image's ImagePositionPatient with z = 0: put the real one back.
        gdcm::Reader reader;
        reader.SetFileName(path.c_str());
        if (!reader.Read()) throw std::runtime_error("GDCM cannot read back " + path.string());
        char position[96];
        std::snprintf(position, sizeof position, "%.10g\\%.10g\\%.10g", ipp[0], ipp[1], ipp[2]);
        put(reader.GetFile().GetDataSet(), 0x0020, 0x0032, gdcm::VR::DS, position);
        gdcm::Writer rewrite;
        rewrite.SetFile(reader.GetFile());
        rewrite.SetFileName(path.c_str());
        if (!rewrite.Write()) throw std::runtime_error("GDCM cannot write " + path.string());
    }
}

Field volumeField(const Volume& v, float outside) {
    return [&v, outside](const std::array<double, 3>& p) {
        double x[3];
        int i0[3];
        for (int a = 0; a < 3; ++a) {
            x[a] = (p[a] - v.origin[a]) / v.spacing[a];
            if (x[a] < 0 || x[a] > v.dims[a] - 1) return outside;
            i0[a] = std::min(static_cast<int>(x[a]), std::max(v.dims[a] - 2, 0));
            x[a] -= i0[a];
        }
        double sum = 0.0;
        for (int c = 0; c < 8; ++c) {
            const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
            const double w =
                (di ? x[0] : 1 - x[0]) * (dj ? x[1] : 1 - x[1]) * (dk ? x[2] : 1 - x[2]);
            if (w == 0.0) continue;
            sum +=
                w * v.at(std::min(i0[0] + di, v.dims[0] - 1), std::min(i0[1] + dj, v.dims[1] - 1),
                         std::min(i0[2] + dk, v.dims[2] - 1));
        }
        return static_cast<float>(sum);
    };
}

const Volume& sampleCt() {
    static const Volume ct = [] {
        Volume v = loadVolume(sourceDir() / "samples/data/ct-head.nhdr");
        const auto e = v.extent();
        for (int a = 0; a < 3; ++a) v.origin[a] = -0.5 * e[a];
        return v;
    }();
    return ct;
}

Field centredCtField() { return volumeField(sampleCt(), -1024.0f); }

}  // namespace tfs::test
