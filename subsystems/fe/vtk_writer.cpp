#include "subsystems/fe/vtk_writer.h"

#include "subsystems/common/atomic_file.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <set>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace catapult::fe {
namespace {

namespace fs = std::filesystem;

constexpr unsigned char kVtkQuad = 9;
constexpr unsigned char kVtkHexahedron = 12;

bool hostIsLittleEndian() {
    const std::uint16_t one = 1;
    unsigned char first = 0;
    std::memcpy(&first, &one, 1);
    return first == 1;
}

std::string xmlEscape(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

std::string exact(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

void base64Append(std::string& out, const unsigned char* data, std::size_t n) {
    static const char kAlphabet[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::size_t i = 0;
    for (; i + 3 <= n; i += 3) {
        const unsigned v = (unsigned(data[i]) << 16) | (unsigned(data[i + 1]) << 8) | data[i + 2];
        out += kAlphabet[(v >> 18) & 63];
        out += kAlphabet[(v >> 12) & 63];
        out += kAlphabet[(v >> 6) & 63];
        out += kAlphabet[v & 63];
    }
    if (n - i == 1) {
        const unsigned v = unsigned(data[i]) << 16;
        out += kAlphabet[(v >> 18) & 63];
        out += kAlphabet[(v >> 12) & 63];
        out += "==";
    } else if (n - i == 2) {
        const unsigned v = (unsigned(data[i]) << 16) | (unsigned(data[i + 1]) << 8);
        out += kAlphabet[(v >> 18) & 63];
        out += kAlphabet[(v >> 12) & 63];
        out += kAlphabet[(v >> 6) & 63];
        out += '=';
    }
}

// The values of one DataArray, kept as text (ASCII) or bytes (binary) as
// they are appended, so neither encoding builds the other.
class ArrayWriter {
public:
    explicit ArrayWriter(VtkEncoding e) : encoding_(e) {}

    void add(double v) {
        put(v, [](double x) { return exact(x); });
    }
    void add(std::int32_t v) {
        put(v, [](std::int32_t x) { return std::to_string(x); });
    }
    void add(std::uint8_t v) {
        put(v, [](std::uint8_t x) { return std::to_string(unsigned(x)); });
    }
    void endLine() {
        if (encoding_ == VtkEncoding::Ascii) text_ += '\n';
    }

    // The element's content: ASCII values, or base64 of the UInt32 byte count
    // followed by base64 of the bytes (the two encoded apart, as VTK reads it).
    std::string content() const {
        if (encoding_ == VtkEncoding::Ascii) return text_;
        if (bytes_.size() > 0xffffffffu)
            throw std::invalid_argument("VTK array larger than 4 GiB (UInt32 header)");
        const std::uint32_t count = std::uint32_t(bytes_.size());
        unsigned char header[4];
        std::memcpy(header, &count, 4);
        std::string out;
        base64Append(out, header, 4);
        base64Append(out, bytes_.data(), bytes_.size());
        return out + '\n';
    }

private:
    template <class T, class Format>
    void put(T v, Format format) {
        if (encoding_ == VtkEncoding::Ascii) {
            if (!text_.empty() && text_.back() != '\n') text_ += ' ';
            text_ += format(v);
        } else {
            unsigned char b[sizeof(T)];
            std::memcpy(b, &v, sizeof(T));
            bytes_.insert(bytes_.end(), b, b + sizeof(T));
        }
    }

    VtkEncoding encoding_;
    std::string text_;
    std::vector<unsigned char> bytes_;
};

void dataArray(std::string& out, const char* type, const std::string& name, int components,
               const ArrayWriter& values, VtkEncoding e) {
    out += "<DataArray type=\"";
    out += type;
    out += '"';
    if (!name.empty()) out += " Name=\"" + xmlEscape(name) + '"';
    if (components > 1) out += " NumberOfComponents=\"" + std::to_string(components) + '"';
    out += e == VtkEncoding::Ascii ? " format=\"ascii\">\n" : " format=\"binary\">\n";
    out += values.content();
    out += "</DataArray>\n";
}

template <class Field>
void checkFields(const std::vector<Field>& fields, std::size_t expected, const char* where) {
    std::set<std::string> names;
    for (const Field& f : fields) {
        if (f.name.empty())
            throw std::invalid_argument(std::string("VTK ") + where + " field with an empty name");
        if (!names.insert(f.name).second)
            throw std::invalid_argument(std::string("VTK ") + where + " field '" + f.name +
                                        "' given twice");
        if (f.values.size() != expected)
            throw std::invalid_argument(std::string("VTK ") + where + " field '" + f.name +
                                        "' has " + std::to_string(f.values.size()) +
                                        " values, expected " + std::to_string(expected));
    }
}

template <std::size_t N>
void checkConnectivity(const std::vector<std::array<int, N>>& cells, std::size_t points,
                       const char* what) {
    for (std::size_t c = 0; c < cells.size(); ++c)
        for (int n : cells[c])
            if (n < 0 || std::size_t(n) >= points)
                throw std::invalid_argument(std::string("VTK ") + what + " " + std::to_string(c) +
                                            " uses point " + std::to_string(n) + ", not in [0, " +
                                            std::to_string(points) + ")");
}

bool safeName(const std::string& s) {
    for (char c : s) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                        (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
        if (!ok) return false;
    }
    return true;
}

}  // namespace

std::string vtuText(const VtkGrid& grid, VtkEncoding e) {
    const std::size_t np = grid.points.size();
    const std::size_t nc = grid.hexahedra.size() + grid.quads.size();
    checkFields(grid.point_vectors, np, "point");
    checkFields(grid.point_scalars, np, "point");
    checkFields(grid.cell_scalars, nc, "cell");
    for (const VtkVectorField& v : grid.point_vectors)
        for (const VtkScalarField& s : grid.point_scalars)
            if (v.name == s.name)
                throw std::invalid_argument("VTK point field '" + v.name + "' given twice");
    checkConnectivity(grid.hexahedra, np, "hexahedron");
    checkConnectivity(grid.quads, np, "quad");
    if (np > 0x7fffffffu || 8 * nc > 0x7fffffffu)
        throw std::invalid_argument("VTK grid too large for Int32 connectivity");

    std::string out;
    out += "<?xml version=\"1.0\"?>\n";
    out += "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"";
    out += hostIsLittleEndian() ? "LittleEndian" : "BigEndian";
    out += "\" header_type=\"UInt32\">\n<UnstructuredGrid>\n";
    out += "<Piece NumberOfPoints=\"" + std::to_string(np) + "\" NumberOfCells=\"" +
           std::to_string(nc) + "\">\n";

    out += "<PointData";
    if (!grid.point_vectors.empty())
        out += " Vectors=\"" + xmlEscape(grid.point_vectors.front().name) + '"';
    if (!grid.point_scalars.empty())
        out += " Scalars=\"" + xmlEscape(grid.point_scalars.front().name) + '"';
    out += ">\n";
    for (const VtkVectorField& f : grid.point_vectors) {
        ArrayWriter a(e);
        for (const Eigen::Vector3d& v : f.values) {
            a.add(v.x());
            a.add(v.y());
            a.add(v.z());
            a.endLine();
        }
        dataArray(out, "Float64", f.name, 3, a, e);
    }
    for (const VtkScalarField& f : grid.point_scalars) {
        ArrayWriter a(e);
        for (double v : f.values) a.add(v);
        a.endLine();
        dataArray(out, "Float64", f.name, 1, a, e);
    }
    out += "</PointData>\n";

    out += "<CellData";
    if (!grid.cell_scalars.empty())
        out += " Scalars=\"" + xmlEscape(grid.cell_scalars.front().name) + '"';
    out += ">\n";
    for (const VtkScalarField& f : grid.cell_scalars) {
        ArrayWriter a(e);
        for (double v : f.values) a.add(v);
        a.endLine();
        dataArray(out, "Float64", f.name, 1, a, e);
    }
    out += "</CellData>\n";

    out += "<Points>\n";
    {
        ArrayWriter a(e);
        for (const Eigen::Vector3d& p : grid.points) {
            a.add(p.x());
            a.add(p.y());
            a.add(p.z());
            a.endLine();
        }
        dataArray(out, "Float64", "Points", 3, a, e);
    }
    out += "</Points>\n";

    out += "<Cells>\n";
    {
        ArrayWriter connectivity(e), offsets(e), types(e);
        std::int32_t end = 0;
        for (const auto& h : grid.hexahedra) {
            for (int n : h) connectivity.add(std::int32_t(n));
            connectivity.endLine();
            offsets.add(end += 8);
            types.add(std::uint8_t(kVtkHexahedron));
        }
        for (const auto& q : grid.quads) {
            for (int n : q) connectivity.add(std::int32_t(n));
            connectivity.endLine();
            offsets.add(end += 4);
            types.add(std::uint8_t(kVtkQuad));
        }
        offsets.endLine();
        types.endLine();
        dataArray(out, "Int32", "connectivity", 1, connectivity, e);
        dataArray(out, "Int32", "offsets", 1, offsets, e);
        dataArray(out, "UInt8", "types", 1, types, e);
    }
    out += "</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
    return out;
}

void writeVtu(const fs::path& path, const VtkGrid& grid, VtkEncoding encoding) {
    writeFileAtomic(path.string(), vtuText(grid, encoding));
}

std::string pvdText(const std::vector<PvdEntry>& entries) {
    std::string out =
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"";
    out += hostIsLittleEndian() ? "LittleEndian" : "BigEndian";
    out += "\">\n<Collection>\n";
    for (const PvdEntry& d : entries) {
        out += "<DataSet timestep=\"" + exact(d.time) + "\" group=\"\" part=\"" +
               std::to_string(d.part) + '"';
        if (!d.part_name.empty()) out += " name=\"" + xmlEscape(d.part_name) + '"';
        out += " file=\"" + xmlEscape(d.file) + "\"/>\n";
    }
    out += "</Collection>\n</VTKFile>\n";
    return out;
}

void writePvd(const fs::path& path, const std::vector<PvdEntry>& entries) {
    writeFileAtomic(path.string(), pvdText(entries));
}

VtkSeries::VtkSeries(fs::path directory, std::string name, VtkEncoding encoding)
    : directory_(std::move(directory)), name_(std::move(name)), encoding_(encoding) {
    if (name_.empty() || !safeName(name_))
        throw std::invalid_argument("VTK series name '" + name_ +
                                    "' is not one or more of letters, digits, '_', '-', '.'");
    std::error_code ec;
    fs::create_directories(directory_, ec);
    if (ec) throw std::runtime_error("cannot create " + directory_.string() + ": " + ec.message());
}

void VtkSeries::writeFrame(double time, const std::vector<VtkPart>& parts) {
    if (!std::isfinite(time))
        throw std::invalid_argument("VTK series '" + name_ + "': time " + exact(time) +
                                    " s is not finite");
    if (frames_ > 0 && !(time > last_time_))
        throw std::invalid_argument("VTK series '" + name_ + "': time " + exact(time) +
                                    " s is not after the previous frame's " + exact(last_time_) +
                                    " s");
    if (parts.empty())
        throw std::invalid_argument("VTK series '" + name_ + "': a frame needs at least one part");

    // Check and format everything before writing anything, so a bad part
    // leaves no partial frame behind.
    std::set<std::string> seen;
    std::map<std::string, int> index = part_index_;
    std::vector<std::pair<PvdEntry, std::string>> files;
    char frame[16];
    std::snprintf(frame, sizeof frame, "%06d", frames_);
    for (const VtkPart& p : parts) {
        if (!p.grid)
            throw std::invalid_argument("VTK series '" + name_ + "': part '" + p.name +
                                        "' has no grid");
        if (!safeName(p.name))
            throw std::invalid_argument("VTK series '" + name_ + "': part name '" + p.name +
                                        "' is not letters, digits, '_', '-', '.'");
        if (!seen.insert(p.name).second)
            throw std::invalid_argument("VTK series '" + name_ + "': part '" + p.name +
                                        "' given twice in one frame");
        PvdEntry entry;
        entry.time = time;
        entry.part = index.emplace(p.name, int(index.size())).first->second;
        entry.part_name = p.name;
        entry.file = name_ + (p.name.empty() ? "" : "_" + p.name) + "_" + frame + ".vtu";
        files.emplace_back(entry, vtuText(*p.grid, encoding_));
    }
    for (const auto& [entry, text] : files) writeFileAtomic((directory_ / entry.file).string(), text);
    part_index_ = std::move(index);
    for (const auto& [entry, text] : files) entries_.push_back(entry);
    ++frames_;
    last_time_ = time;
    writePvd(pvdPath(), entries_);
}

void VtkSeries::writeFrame(double time, const VtkGrid& grid) {
    writeFrame(time, std::vector<VtkPart>{VtkPart{"", &grid}});
}

}  // namespace catapult::fe
