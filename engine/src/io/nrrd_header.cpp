#include "nrrd_header.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include "raw_data.h"
#include "tfs/core/error.h"

namespace tfs::io_detail {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxHeaderBytes = 1 << 20;

std::string trim(const std::string& s) {
    const auto first = s.find_first_not_of(" \t\r");
    if (first == std::string::npos) return {};
    return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

std::vector<std::string> words(const std::string& s) {
    std::istringstream in(s);
    std::vector<std::string> out;
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

// NRRD allows many spellings of each type ("short", "signed short int", "int16_t" ...).
ScalarType nrrdType(const std::string& value, const std::string& file) {
    std::string name;
    for (const auto& w : words(lowerCase(value))) name += (name.empty() ? "" : " ") + w;
    static const std::map<std::string, ScalarType> types = {
        {"signed char", ScalarType::Int8},
        {"int8", ScalarType::Int8},
        {"int8_t", ScalarType::Int8},
        {"uchar", ScalarType::UInt8},
        {"unsigned char", ScalarType::UInt8},
        {"uint8", ScalarType::UInt8},
        {"uint8_t", ScalarType::UInt8},
        {"short", ScalarType::Int16},
        {"short int", ScalarType::Int16},
        {"signed short", ScalarType::Int16},
        {"signed short int", ScalarType::Int16},
        {"int16", ScalarType::Int16},
        {"int16_t", ScalarType::Int16},
        {"ushort", ScalarType::UInt16},
        {"unsigned short", ScalarType::UInt16},
        {"unsigned short int", ScalarType::UInt16},
        {"uint16", ScalarType::UInt16},
        {"uint16_t", ScalarType::UInt16},
        {"int", ScalarType::Int32},
        {"signed int", ScalarType::Int32},
        {"int32", ScalarType::Int32},
        {"int32_t", ScalarType::Int32},
        {"uint", ScalarType::UInt32},
        {"unsigned int", ScalarType::UInt32},
        {"uint32", ScalarType::UInt32},
        {"uint32_t", ScalarType::UInt32},
        {"float", ScalarType::Float32},
        {"double", ScalarType::Float64},
        // Not NRRD spellings, but what tfs::toString writes.
        {"float32", ScalarType::Float32},
        {"float64", ScalarType::Float64}};
    if (auto it = types.find(name); it != types.end()) return it->second;
    if (name.find("long") != std::string::npos || name.find("64") != std::string::npos ||
        name == "block")
        throw InputError(file, "unsupported NRRD type '" + value + "'");
    throw InputError(file, "unknown NRRD type '" + value + "'");
}

double number(const std::string& text, const std::string& file, const std::string& field) {
    const std::string t = lowerCase(text);
    if (t == "nan") return std::nan("");
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0')
        throw InputError(file, "bad number '" + text + "' in NRRD field '" + field + "'");
    return v;
}

long long integer(const std::string& text, const std::string& file, const std::string& field) {
    char* end = nullptr;
    const long long v = std::strtoll(text.c_str(), &end, 10);
    if (end == text.c_str() || *end != '\0')
        throw InputError(file, "bad integer '" + text + "' in NRRD field '" + field + "'");
    return v;
}

// "(1,0,0) (0,1.5,0) none" -> one entry per axis; nullopt for "none".
std::vector<std::optional<std::vector<double>>> vectors(const std::string& value,
                                                        const std::string& file,
                                                        const std::string& field) {
    std::vector<std::optional<std::vector<double>>> out;
    std::size_t pos = 0;
    while ((pos = value.find_first_not_of(" \t", pos)) != std::string::npos) {
        if (value[pos] == '(') {
            const auto close = value.find(')', pos);
            if (close == std::string::npos)
                throw InputError(file, "unbalanced '(' in NRRD field '" + field + "'");
            std::vector<double> v;
            std::stringstream parts(value.substr(pos + 1, close - pos - 1));
            for (std::string part; std::getline(parts, part, ',');)
                v.push_back(number(trim(part), file, field));
            out.emplace_back(std::move(v));
            pos = close + 1;
        } else {
            const auto end = value.find_first_of(" \t", pos);
            const std::string word = value.substr(pos, end - pos);
            if (lowerCase(word) != "none")
                throw InputError(file, "bad vector '" + word + "' in NRRD field '" + field + "'");
            out.emplace_back(std::nullopt);
            pos = end;
        }
    }
    return out;
}

bool isComponentKind(const std::string& kind) {
    static const char* const spatial[] = {"domain", "space", "none", "???", ""};
    for (const char* k : spatial)
        if (kind == k) return false;
    return kind != "time";
}

struct RawFields {
    std::map<std::string, std::string> values;  // lower-cased field name -> value
};

// Reads "field: value" lines up to the blank line (or the end of a detached header).
RawFields readFields(const fs::path& path, NrrdHeader& header, bool& sawBlankLine) {
    const std::string file = displayName(path);
    fileSize(path);  // missing file / folder
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(file, "cannot open file");
    // Check the magic before reading a whole line: a mislabelled binary file may have none.
    char magic[8] = {};
    in.read(magic, sizeof magic);
    if (!in || std::string(magic, 7) != "NRRD000")
        throw InputError(file, "is not a NRRD file (no 'NRRD000x' magic on the first line)");
    // At most the first 1 MiB is read, in one go: a header line of gigabytes (no newline) must
    // not be read into memory to find out.
    in.seekg(0);
    std::string head(kMaxHeaderBytes, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    RawFields fields;
    sawBlankLine = false;
    std::size_t pos = head.find('\n');  // past the magic line
    if (pos == std::string::npos)
        throw InputError(file, "NRRD header has no end (no blank line in the first 1 MiB)");
    ++pos;
    while (true) {
        const std::size_t end = head.find('\n', pos);
        if (end == std::string::npos) {
            if (head.size() >= kMaxHeaderBytes)
                throw InputError(file, "NRRD header has no end (no blank line in the first 1 MiB)");
            // A detached header may end at the end of the file without a blank line.
            if (pos < head.size()) {
                std::string line = head.substr(pos);
                if (!line.empty() && line.back() == '\r') line.pop_back();
                if (!line.empty() && line[0] != '#') {
                    const auto colon = line.find(':');
                    if (colon == std::string::npos)
                        throw InputError(file,
                                         "malformed NRRD header line '" + line.substr(0, 60) + "'");
                    if (line.find(":=") != colon)
                        fields.values[lowerCase(trim(line.substr(0, colon)))] =
                            trim(line.substr(colon + 1));
                }
            }
            break;
        }
        std::string line = head.substr(pos, end - pos);
        pos = end + 1;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) {
            sawBlankLine = true;
            header.dataOffset = pos;
            break;
        }
        if (line[0] == '#') continue;
        const auto keyValue = line.find(":=");
        const auto colon = line.find(':');
        if (colon == std::string::npos)
            throw InputError(file, "malformed NRRD header line '" + line.substr(0, 60) + "'");
        if (keyValue == colon) continue;  // key/value pairs carry no layout information
        fields.values[lowerCase(trim(line.substr(0, colon)))] = trim(line.substr(colon + 1));
    }
    return fields;
}

}  // namespace

NrrdHeader parseNrrdHeader(const fs::path& path) {
    const std::string file = displayName(path);
    NrrdHeader header;
    bool sawBlankLine = false;
    const RawFields raw = readFields(path, header, sawBlankLine);
    const auto field = [&](std::initializer_list<const char*> names) -> std::optional<std::string> {
        for (const char* n : names)
            if (auto it = raw.values.find(n); it != raw.values.end()) return it->second;
        return std::nullopt;
    };
    const auto required = [&](const char* name) {
        auto v = field({name});
        if (!v) throw InputError(file, std::string("NRRD header lacks the '") + name + "' field");
        return *v;
    };

    header.type = nrrdType(required("type"), file);
    const long long dimension = integer(required("dimension"), file, "dimension");
    const auto sizeWords = words(required("sizes"));
    if (dimension < 1 || static_cast<long long>(sizeWords.size()) != dimension)
        throw InputError(file, "NRRD 'sizes' lists " + std::to_string(sizeWords.size()) +
                                   " values for dimension " + std::to_string(dimension));
    const auto kindWords = words(lowerCase(field({"kinds"}).value_or("")));
    const auto spacingWords = words(field({"spacings"}).value_or(""));
    const auto directions =
        vectors(field({"space directions"}).value_or(""), file, "space directions");
    // Per-axis fields list one entry per axis (NRRD spec); fewer or more means the header was
    // written for other data, and guessing the missing axes would mis-scale the volume.
    if (!spacingWords.empty() && static_cast<long long>(spacingWords.size()) != dimension)
        throw InputError(file, "NRRD 'spacings' lists " + std::to_string(spacingWords.size()) +
                                   " values for dimension " + std::to_string(dimension));
    if (!directions.empty() && static_cast<long long>(directions.size()) != dimension)
        throw InputError(file, "NRRD 'space directions' lists " +
                                   std::to_string(directions.size()) + " entries for dimension " +
                                   std::to_string(dimension));
    for (const auto& d : directions) {
        if (!d) continue;
        if (d->size() != 3)
            throw InputError(file, "NRRD 'space directions' vectors must have 3 components, got " +
                                       std::to_string(d->size()));
        for (double c : *d)
            if (!std::isfinite(c))
                throw InputError(file, "NRRD 'space directions' holds a non-finite component");
    }

    // Keep the spatial axes; an axis of size 1 of any kind can be dropped without touching the
    // data layout. Anything else is vector or 4-D data.
    int spatial = 0;
    for (long long a = 0; a < dimension; ++a) {
        const long long size = integer(sizeWords[a], file, "sizes");
        if (size < 1 || size > std::numeric_limits<int>::max())
            throw InputError(file, "NRRD 'sizes' must be positive, got " + sizeWords[a]);
        const std::string kind = a < static_cast<long long>(kindWords.size()) ? kindWords[a] : "";
        const bool noDirection =
            a < static_cast<long long>(directions.size()) && !directions[a].has_value();
        if (isComponentKind(kind) || noDirection || spatial == 3) {
            if (size == 1) continue;
            if (isComponentKind(kind) || (noDirection && a == 0))
                throw InputError(file, "holds " + std::to_string(size) + "-component (" +
                                           (kind.empty() ? "vector" : kind) +
                                           ") voxels; only scalar volumes are supported");
            throw InputError(file, "holds " + std::to_string(dimension) +
                                       "-D data; only 3-D scalar volumes are supported");
        }
        header.dims[spatial] = static_cast<int>(size);
        if (a < static_cast<long long>(directions.size())) {
            double norm2 = 0.0;
            for (double c : *directions[a]) norm2 += c * c;
            header.spacing[spatial] = std::sqrt(norm2);
            if (norm2 > 0 && directions[a]->size() == 3)
                for (int c = 0; c < 3; ++c)
                    header.axes[spatial][c] = (*directions[a])[c] / header.spacing[spatial];
        } else if (a < static_cast<long long>(spacingWords.size())) {
            // "nan" is the spec's "no spacing known" and keeps 1 mm; infinity is an error.
            const double s = number(spacingWords[a], file, "spacings");
            if (std::isinf(s))
                throw InputError(
                    file, "NRRD 'spacings' value '" + spacingWords[a] + "' is not a finite number");
            if (std::isfinite(s)) header.spacing[spatial] = std::abs(s);
        }
        ++spatial;
    }
    if (auto origin = field({"space origin"})) {
        const auto v = vectors(*origin, file, "space origin");
        if (v.size() != 1 || !v[0] || v[0]->size() != 3)
            throw InputError(
                file, "NRRD 'space origin' must be one vector of 3 numbers, got '" + *origin + "'");
        for (std::size_t i = 0; i < 3; ++i) header.origin[i] = (*v[0])[i];
    }
    // An anatomical space: flip what it measures towards right or anterior into LPS.
    const std::string space = lowerCase(field({"space"}).value_or(""));
    std::array<double, 3> sign{1, 1, 1};
    bool anatomical = true;
    if (space == "left-posterior-superior" || space == "lps" || space == "3d-left-handed")
        sign = {1, 1, 1};
    else if (space == "right-anterior-superior" || space == "ras" || space == "3d-right-handed")
        sign = {-1, -1, 1};
    else if (space == "left-anterior-superior" || space == "las")
        sign = {1, -1, 1};
    else
        anatomical = false;
    if (anatomical && !directions.empty()) {
        header.orientationKnown = true;
        for (auto& axis : header.axes)
            for (int c = 0; c < 3; ++c) axis[c] *= sign[c];
        for (int c = 0; c < 3; ++c) header.origin[c] *= sign[c];
    }

    const std::string encoding = lowerCase(field({"encoding"}).value_or("raw"));
    if (encoding == "raw") {
        header.encoding = NrrdEncoding::Raw;
    } else if (encoding == "gzip" || encoding == "gz") {
        header.encoding = NrrdEncoding::Gzip;
    } else if (encoding == "ascii" || encoding == "text" || encoding == "txt") {
        header.encoding = NrrdEncoding::Ascii;
    } else {
        throw InputError(
            file, "unsupported NRRD encoding '" + encoding + "' (raw, gzip and ascii are read)");
    }
    const std::string endian = lowerCase(field({"endian"}).value_or("little"));
    if (endian != "little" && endian != "big")
        throw InputError(file, "bad NRRD endian '" + endian + "'");
    header.bigEndian = endian == "big";
    if (auto skip = field({"byte skip", "byteskip"}))
        header.byteSkip = integer(*skip, file, "byte skip");
    if (auto skip = field({"line skip", "lineskip"}))
        header.lineSkip = integer(*skip, file, "line skip");
    if (header.byteSkip < -1 || header.lineSkip < 0)
        throw InputError(file, "bad NRRD byte skip or line skip");
    if (header.byteSkip == -1 && header.encoding != NrrdEncoding::Raw)
        throw InputError(file, "NRRD 'byte skip: -1' is only valid with raw encoding");

    if (auto dataFile = field({"data file", "datafile"})) {
        // "LIST" and "<printf pattern> <min> <max> <step>" name several files.
        const auto parts = words(*dataFile);
        if (parts.empty() || parts[0] == "LIST" ||
            (parts.size() >= 4 && parts[0].find('%') != std::string::npos))
            throw InputError(
                file, "multi-file NRRD data ('data file: " + *dataFile + "') is not supported");
        fs::path data = *dataFile;
        header.dataFile = data.is_absolute() ? data : path.parent_path() / data;
        header.dataOffset = 0;
    } else {
        if (!sawBlankLine)
            throw InputError(file, "NRRD header has neither a 'data file' nor attached data");
        header.dataFile = path;
    }
    return header;
}

}  // namespace tfs::io_detail
