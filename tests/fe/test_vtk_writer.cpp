// Tests of the VTK writer (subsystems/fe/vtk_writer.h): the written .vtu
// reads back, through a small XML reader and base64 decoder written here
// (no VTK, no Python), to the same points, cells, types and data, bit for
// bit in both encodings; the .pvd lists the files and times in order; files
// appear whole (no temporary left behind); bad input is refused with a
// message naming what is wrong.
#include "subsystems/fe/vtk_writer.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "subsystems/fe/tyre_mesh.h"

namespace catapult::fe {
namespace {

namespace fs = std::filesystem;

// --- a minimal XML reader: elements, attributes, text ----------------------

struct XmlNode {
    std::string name;
    std::map<std::string, std::string> attributes;
    std::string text;
    std::vector<XmlNode> children;

    const XmlNode& child(const std::string& n) const {
        for (const XmlNode& c : children)
            if (c.name == n) return c;
        throw std::runtime_error("no <" + n + "> in <" + name + ">");
    }
    std::vector<const XmlNode*> all(const std::string& n) const {
        std::vector<const XmlNode*> out;
        for (const XmlNode& c : children)
            if (c.name == n) out.push_back(&c);
        return out;
    }
    const std::string& attr(const std::string& n) const {
        const auto it = attributes.find(n);
        if (it == attributes.end())
            throw std::runtime_error("no attribute " + n + " on <" + name + ">");
        return it->second;
    }
};

class XmlReader {
public:
    explicit XmlReader(std::string text) : s_(std::move(text)) {}

    XmlNode document() {
        skipSpace();
        if (s_.compare(i_, 5, "<?xml") == 0) i_ = s_.find("?>", i_) + 2;
        skipSpace();
        XmlNode root = element();
        skipSpace();
        if (i_ != s_.size()) throw std::runtime_error("text after the root element");
        return root;
    }

private:
    void skipSpace() {
        while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
    }
    void expect(char c) {
        if (i_ >= s_.size() || s_[i_] != c)
            throw std::runtime_error(std::string("expected '") + c + "' at " + std::to_string(i_));
        ++i_;
    }
    std::string name() {
        const std::size_t start = i_;
        while (i_ < s_.size() &&
               (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_'))
            ++i_;
        if (i_ == start) throw std::runtime_error("expected a name at " + std::to_string(i_));
        return s_.substr(start, i_ - start);
    }
    static std::string unescape(const std::string& v) {
        std::string out;
        for (std::size_t k = 0; k < v.size(); ++k) {
            if (v[k] != '&') {
                out += v[k];
                continue;
            }
            const std::size_t end = v.find(';', k);
            const std::string entity = v.substr(k, end - k + 1);
            out += entity == "&amp;" ? "&" : entity == "&lt;" ? "<" : entity == "&gt;" ? ">" : "\"";
            k = end;
        }
        return out;
    }
    XmlNode element() {
        XmlNode n;
        expect('<');
        n.name = name();
        for (;;) {
            skipSpace();
            if (s_.compare(i_, 2, "/>") == 0) {
                i_ += 2;
                return n;
            }
            if (s_[i_] == '>') {
                ++i_;
                break;
            }
            const std::string key = name();
            skipSpace();
            expect('=');
            skipSpace();
            expect('"');
            const std::size_t end = s_.find('"', i_);
            if (!n.attributes.emplace(key, unescape(s_.substr(i_, end - i_))).second)
                throw std::runtime_error("attribute " + key + " twice");
            i_ = end + 1;
        }
        for (;;) {
            const std::size_t lt = s_.find('<', i_);
            if (lt == std::string::npos) throw std::runtime_error("<" + n.name + "> not closed");
            n.text += s_.substr(i_, lt - i_);
            i_ = lt;
            if (s_.compare(i_, 2, "</") == 0) {
                i_ += 2;
                if (name() != n.name) throw std::runtime_error("mismatched </" + n.name + ">");
                skipSpace();
                expect('>');
                return n;
            }
            n.children.push_back(element());
        }
    }

    std::string s_;
    std::size_t i_ = 0;
};

std::string readFile(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    if (!f) throw std::runtime_error("cannot read " + p.string());
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

XmlNode parseFile(const fs::path& p) {
    return XmlReader(readFile(p)).document();
}

// --- decoding DataArrays ---------------------------------------------------

std::vector<unsigned char> base64Decode(const std::string& s) {
    auto value = [](char c) -> int {
        if (c >= 'A' && c <= 'Z') return c - 'A';
        if (c >= 'a' && c <= 'z') return c - 'a' + 26;
        if (c >= '0' && c <= '9') return c - '0' + 52;
        if (c == '+') return 62;
        if (c == '/') return 63;
        return -1;
    };
    std::vector<unsigned char> out;
    if (s.size() % 4 != 0) throw std::runtime_error("base64 length not a multiple of 4");
    for (std::size_t k = 0; k < s.size(); k += 4) {
        int v[4];
        int pads = 0;
        for (int j = 0; j < 4; ++j) {
            if (s[k + j] == '=') {
                v[j] = 0;
                ++pads;
            } else if ((v[j] = value(s[k + j])) < 0) {
                throw std::runtime_error("not base64");
            }
        }
        const unsigned w =
            (unsigned(v[0]) << 18) | (unsigned(v[1]) << 12) | (unsigned(v[2]) << 6) | v[3];
        out.push_back(static_cast<unsigned char>(w >> 16));
        if (pads < 2) out.push_back(static_cast<unsigned char>(w >> 8));
        if (pads < 1) out.push_back(static_cast<unsigned char>(w));
    }
    return out;
}

std::string stripSpace(const std::string& s) {
    std::string out;
    for (char c : s)
        if (!std::isspace(static_cast<unsigned char>(c))) out += c;
    return out;
}

// Values of a DataArray as doubles (Int32 and UInt8 are exact in a double).
std::vector<double> values(const XmlNode& array) {
    const std::string& type = array.attr("type");
    std::vector<double> out;
    if (array.attr("format") == "ascii") {
        // strtod, not operator>>: the latter fails on subnormal numbers.
        const char* p = array.text.c_str();
        for (;;) {
            char* end = nullptr;
            const double v = std::strtod(p, &end);
            if (end == p) break;
            out.push_back(v);
            p = end;
        }
        return out;
    }
    EXPECT_EQ(array.attr("format"), "binary");
    // The UInt32 byte count is encoded on its own (8 characters), then the data.
    const std::string b64 = stripSpace(array.text);
    const std::vector<unsigned char> header = base64Decode(b64.substr(0, 8));
    const std::vector<unsigned char> data = base64Decode(b64.substr(8));
    EXPECT_EQ(header.size(), 4u);
    std::uint32_t count = 0;
    std::memcpy(&count, header.data(), 4);
    EXPECT_EQ(count, data.size()) << array.attr("Name");
    const std::size_t size = type == "Float64" ? 8 : type == "Int32" ? 4 : 1;
    for (std::size_t k = 0; k + size <= data.size(); k += size) {
        if (type == "Float64") {
            double v;
            std::memcpy(&v, &data[k], 8);
            out.push_back(v);
        } else if (type == "Int32") {
            std::int32_t v;
            std::memcpy(&v, &data[k], 4);
            out.push_back(v);
        } else {
            out.push_back(data[k]);
        }
    }
    return out;
}

const XmlNode& arrayNamed(const XmlNode& parent, const std::string& name) {
    for (const XmlNode* a : parent.all("DataArray"))
        if (a->attributes.count("Name") && a->attr("Name") == name) return *a;
    throw std::runtime_error("no DataArray " + name + " in <" + parent.name + ">");
}

// --- fixtures --------------------------------------------------------------

class TempDir {
public:
    TempDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = fs::temp_directory_path() /
                ("catapult_vtk_" + std::to_string(::getpid()) + "_" + info->name());
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

// Two unit hexahedra side by side along x (12 points) and a quad on the
// top face of the first; values that need all 17 digits.
VtkGrid twoHexesAndAQuad() {
    VtkGrid g;
    for (int z = 0; z <= 1; ++z)
        for (int y = 0; y <= 1; ++y)
            for (int x = 0; x <= 2; ++x)
                g.points.emplace_back(x + 0.1, y / 3.0, z * 1e-7 + 1.0 / 7.0);
    auto id = [](int x, int y, int z) { return x + 3 * y + 6 * z; };
    for (int x = 0; x < 2; ++x)
        g.hexahedra.push_back({id(x, 0, 0), id(x + 1, 0, 0), id(x + 1, 1, 0), id(x, 1, 0),
                               id(x, 0, 1), id(x + 1, 0, 1), id(x + 1, 1, 1), id(x, 1, 1)});
    g.quads.push_back({id(0, 0, 1), id(1, 0, 1), id(1, 1, 1), id(0, 1, 1)});
    VtkVectorField u{"displacement", {}}, v{"velocity", {}};
    VtkScalarField m{"mass", {}};
    for (std::size_t n = 0; n < g.points.size(); ++n) {
        u.values.emplace_back(1e-3 * n, -2.0 / 3.0, 5e-320 * double(n));  // one denormal
        v.values.emplace_back(75.0, 0.0, -1.0 / double(n + 1));
        m.values.push_back(0.25 * n);
    }
    g.point_vectors = {u, v};
    g.point_scalars = {m};
    g.cell_scalars = {{"region", {1.0, 0.0, 2.0}}, {"strain", {0.1, 1.0 / 3.0, -0.0}}};
    return g;
}

void expectReadsBack(const XmlNode& root, const VtkGrid& g) {
    ASSERT_EQ(root.name, "VTKFile");
    EXPECT_EQ(root.attr("type"), "UnstructuredGrid");
    EXPECT_EQ(root.attr("header_type"), "UInt32");
    EXPECT_EQ(root.attr("byte_order"), "LittleEndian");  // the build machines are little-endian
    const XmlNode& piece = root.child("UnstructuredGrid").child("Piece");
    const std::size_t nc = g.hexahedra.size() + g.quads.size();
    EXPECT_EQ(piece.attr("NumberOfPoints"), std::to_string(g.points.size()));
    EXPECT_EQ(piece.attr("NumberOfCells"), std::to_string(nc));

    const XmlNode& points = piece.child("Points").child("DataArray");
    EXPECT_EQ(points.attr("NumberOfComponents"), "3");
    const std::vector<double> p = values(points);
    ASSERT_EQ(p.size(), 3 * g.points.size());
    for (std::size_t n = 0; n < g.points.size(); ++n)
        for (int c = 0; c < 3; ++c) EXPECT_EQ(p[3 * n + c], g.points[n][c]) << "point " << n;

    const XmlNode& cells = piece.child("Cells");
    const std::vector<double> conn = values(arrayNamed(cells, "connectivity"));
    const std::vector<double> offsets = values(arrayNamed(cells, "offsets"));
    const std::vector<double> types = values(arrayNamed(cells, "types"));
    ASSERT_EQ(offsets.size(), nc);
    ASSERT_EQ(types.size(), nc);
    ASSERT_EQ(conn.size(), 8 * g.hexahedra.size() + 4 * g.quads.size());
    std::size_t at = 0;
    for (std::size_t c = 0; c < g.hexahedra.size(); ++c) {
        EXPECT_EQ(types[c], 12);
        for (int k = 0; k < 8; ++k) EXPECT_EQ(conn[at + k], g.hexahedra[c][k]);
        at += 8;
        EXPECT_EQ(offsets[c], double(at));
    }
    for (std::size_t c = 0; c < g.quads.size(); ++c) {
        EXPECT_EQ(types[g.hexahedra.size() + c], 9);
        for (int k = 0; k < 4; ++k) EXPECT_EQ(conn[at + k], g.quads[c][k]);
        at += 4;
        EXPECT_EQ(offsets[g.hexahedra.size() + c], double(at));
    }

    const XmlNode& pd = piece.child("PointData");
    if (!g.point_vectors.empty()) {
        EXPECT_EQ(pd.attr("Vectors"), g.point_vectors.front().name);
    }
    for (const VtkVectorField& f : g.point_vectors) {
        const XmlNode& a = arrayNamed(pd, f.name);
        EXPECT_EQ(a.attr("NumberOfComponents"), "3");
        const std::vector<double> v = values(a);
        ASSERT_EQ(v.size(), 3 * f.values.size()) << f.name;
        for (std::size_t n = 0; n < f.values.size(); ++n)
            for (int c = 0; c < 3; ++c)
                EXPECT_EQ(v[3 * n + c], f.values[n][c]) << f.name << " " << n;
    }
    for (const VtkScalarField& f : g.point_scalars)
        EXPECT_EQ(values(arrayNamed(pd, f.name)), f.values);
    const XmlNode& cd = piece.child("CellData");
    for (const VtkScalarField& f : g.cell_scalars)
        EXPECT_EQ(values(arrayNamed(cd, f.name)), f.values);
}

std::vector<std::string> filesIn(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

// ---------------------------------------------------------------------------

TEST(VtkWriter, AsciiGridReadsBackBitForBit) {
    TempDir dir;
    const VtkGrid g = twoHexesAndAQuad();
    writeVtu(dir.path() / "grid.vtu", g, VtkEncoding::Ascii);
    const XmlNode root = parseFile(dir.path() / "grid.vtu");
    expectReadsBack(root, g);
    EXPECT_EQ(root.child("UnstructuredGrid")
                  .child("Piece")
                  .child("Points")
                  .child("DataArray")
                  .attr("format"),
              "ascii");
}

TEST(VtkWriter, Base64GridReadsBackBitForBit) {
    TempDir dir;
    const VtkGrid g = twoHexesAndAQuad();
    writeVtu(dir.path() / "grid.vtu", g, VtkEncoding::Base64);
    const XmlNode root = parseFile(dir.path() / "grid.vtu");
    expectReadsBack(root, g);
    EXPECT_EQ(root.child("UnstructuredGrid")
                  .child("Piece")
                  .child("Points")
                  .child("DataArray")
                  .attr("format"),
              "binary");
}

TEST(VtkWriter, EmptyGridIsValid) {
    for (VtkEncoding e : {VtkEncoding::Ascii, VtkEncoding::Base64}) {
        const XmlNode root = XmlReader(vtuText(VtkGrid{}, e)).document();
        expectReadsBack(root, VtkGrid{});
    }
}

TEST(VtkWriter, TyreMeshWritesHexahedraThenQuads) {
    TempDir dir;
    const TyreMesh m = generateTyreMesh(TyreGeometry{});
    VtkGrid g;
    g.points = m.nodes;
    g.hexahedra = m.hexahedra;
    g.quads = m.inner_quads;
    g.quads.insert(g.quads.end(), m.rim_quads.begin(), m.rim_quads.end());
    VtkScalarField region{"region", {}};
    for (TyreRegion r : m.region) region.values.push_back(r == TyreRegion::Tread ? 1.0 : 0.0);
    for (std::size_t q = 0; q < g.quads.size(); ++q) region.values.push_back(-1.0);
    g.cell_scalars = {region};
    // Full-precision values, as a simulation produces them.
    VtkVectorField u{"displacement", {}};
    for (const Eigen::Vector3d& x : m.nodes)
        u.values.push_back(Eigen::Vector3d(0.013 * x.y(), 0.0, -0.07 * x.x()));
    g.point_vectors = {u};
    writeVtu(dir.path() / "tyre.vtu", g, VtkEncoding::Base64);
    writeVtu(dir.path() / "tyre_ascii.vtu", g, VtkEncoding::Ascii);
    for (const char* f : {"tyre.vtu", "tyre_ascii.vtu"}) {
        const XmlNode root = parseFile(dir.path() / f);
        expectReadsBack(root, g);
        const XmlNode& cells = root.child("UnstructuredGrid").child("Piece").child("Cells");
        const std::vector<double> types = values(arrayNamed(cells, "types"));
        EXPECT_EQ(std::count(types.begin(), types.end(), 12.0), long(m.hexahedra.size()));
        EXPECT_EQ(std::count(types.begin(), types.end(), 9.0),
                  long(m.inner_quads.size() + m.rim_quads.size()));
    }
    const auto binary = fs::file_size(dir.path() / "tyre.vtu");
    const auto ascii = fs::file_size(dir.path() / "tyre_ascii.vtu");
    std::printf("[ figures  ] default nose tyre mesh: base64 %ju bytes, ascii %ju bytes\n",
                std::uintmax_t(binary), std::uintmax_t(ascii));
    // A double takes 10.7 base64 characters against up to 24 for 17 digits;
    // small connectivity integers are about even.
    EXPECT_LT(binary, ascii);
}

TEST(VtkWriter, RefusesInconsistentGridsNamingTheField) {
    auto expectError = [](const VtkGrid& g, const std::string& needle) {
        try {
            vtuText(g);
            ADD_FAILURE() << "no error, expected " << needle;
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    VtkGrid g = twoHexesAndAQuad();
    g.point_vectors[1].values.pop_back();
    expectError(g, "'velocity' has 11 values, expected 12");
    g = twoHexesAndAQuad();
    g.cell_scalars[0].values.push_back(0);
    expectError(g, "'region' has 4 values, expected 3");
    g = twoHexesAndAQuad();
    g.hexahedra[1][6] = 12;
    expectError(g, "hexahedron 1 uses point 12");
    g = twoHexesAndAQuad();
    g.quads[0][0] = -1;
    expectError(g, "quad 0 uses point -1");
    g = twoHexesAndAQuad();
    g.point_scalars[0].name = "";
    expectError(g, "empty name");
    g = twoHexesAndAQuad();
    g.point_scalars[0].name = "velocity";
    expectError(g, "'velocity' given twice");
}

TEST(VtkWriter, UnwritablePathFailsNamingTheFile) {
    TempDir dir;
    const fs::path target = dir.path() / "missing_folder" / "grid.vtu";
    try {
        writeVtu(target, twoHexesAndAQuad());
        ADD_FAILURE() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("missing_folder"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(target));
}

TEST(VtkSeries, PvdListsFilesAndTimesInOrder) {
    TempDir dir;
    VtkGrid tyre = twoHexesAndAQuad();
    VtkGrid rim;
    rim.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    rim.quads = {{0, 1, 2, 3}};
    VtkSeries series(dir.path() / "vtk", "fe");
    const std::vector<double> times = {0.0, 1e-3, 2.5e-3};
    for (double t : times) {
        for (auto& p : tyre.points) p.z() += 0.01;
        series.writeFrame(t, {{"tyre", &tyre}, {"rim", &rim}});
    }
    EXPECT_EQ(series.frames(), 3);

    const XmlNode pvd = parseFile(series.pvdPath());
    EXPECT_EQ(series.pvdPath(), dir.path() / "vtk" / "fe.pvd");
    EXPECT_EQ(pvd.attr("type"), "Collection");
    const auto sets = pvd.child("Collection").all("DataSet");
    ASSERT_EQ(sets.size(), 6u);
    for (std::size_t k = 0; k < sets.size(); ++k) {
        const std::size_t frame = k / 2;
        const bool is_tyre = k % 2 == 0;
        EXPECT_EQ(std::stod(sets[k]->attr("timestep")), times[frame]);
        EXPECT_EQ(sets[k]->attr("part"), is_tyre ? "0" : "1");
        EXPECT_EQ(sets[k]->attr("name"), is_tyre ? "tyre" : "rim");
        char expected[64];
        std::snprintf(expected, sizeof expected, "fe_%s_%06zu.vtu", is_tyre ? "tyre" : "rim",
                      frame);
        EXPECT_EQ(sets[k]->attr("file"), expected);
        // Each listed file exists next to the .pvd and holds its part.
        const XmlNode vtu = parseFile(dir.path() / "vtk" / sets[k]->attr("file"));
        EXPECT_EQ(vtu.child("UnstructuredGrid").child("Piece").attr("NumberOfPoints"),
                  is_tyre ? "12" : "4");
        if (is_tyre) {
            const std::vector<double> p = values(
                vtu.child("UnstructuredGrid").child("Piece").child("Points").child("DataArray"));
            EXPECT_NEAR(p[2], 1.0 / 7.0 + 0.01 * double(frame + 1), 1e-15);  // three sums
        }
    }
    EXPECT_EQ(series.entries().size(), 6u);
}

TEST(VtkSeries, FilesAppearWholeAndUnnamedPartsUseTheSeriesName) {
    TempDir dir;
    const VtkGrid g = twoHexesAndAQuad();
    VtkSeries series(dir.path(), "tyre", VtkEncoding::Ascii);
    series.writeFrame(0.0, g);
    EXPECT_EQ(filesIn(dir.path()), (std::vector<std::string>{"tyre.pvd", "tyre_000000.vtu"}));
    series.writeFrame(0.5, g);
    EXPECT_EQ(filesIn(dir.path()),
              (std::vector<std::string>{"tyre.pvd", "tyre_000000.vtu", "tyre_000001.vtu"}));
    const XmlNode pvd = parseFile(series.pvdPath());  // alive while `sets` points into it
    const auto sets = pvd.child("Collection").all("DataSet");
    ASSERT_EQ(sets.size(), 2u);
    EXPECT_EQ(sets[1]->attr("timestep"), "0.5");
    EXPECT_EQ(sets[1]->attr("file"), "tyre_000001.vtu");
    EXPECT_EQ(sets[1]->attributes.count("name"), 0u);
    // Rewriting a file replaces it whole.
    writeVtu(dir.path() / "tyre_000000.vtu", VtkGrid{});
    EXPECT_EQ(parseFile(dir.path() / "tyre_000000.vtu")
                  .child("UnstructuredGrid")
                  .child("Piece")
                  .attr("NumberOfPoints"),
              "0");
    EXPECT_EQ(filesIn(dir.path()).size(), 3u);
}

TEST(VtkSeries, RefusesBadFramesWithoutWritingAnything) {
    TempDir dir;
    const VtkGrid g = twoHexesAndAQuad();
    VtkGrid bad = g;
    bad.cell_scalars[0].values.clear();
    VtkSeries series(dir.path(), "fe");
    series.writeFrame(1.0, g);
    auto expectError = [&](double t, const std::vector<VtkPart>& parts, const std::string& needle) {
        try {
            series.writeFrame(t, parts);
            ADD_FAILURE() << "no error, expected " << needle;
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    expectError(1.0, {{"", &g}}, "is not after the previous frame's 1 s");
    expectError(0.5, {{"", &g}}, "is not after");
    expectError(std::nan(""), {{"", &g}}, "is not finite");
    expectError(2.0, {}, "at least one part");
    expectError(2.0, {{"a", &g}, {"a", &g}}, "'a' given twice");
    expectError(2.0, {{"a/b", &g}}, "part name 'a/b'");
    expectError(2.0, {{"a", nullptr}}, "has no grid");
    // A bad grid in the second part: the first part is not written either.
    expectError(2.0, {{"good", &g}, {"bad", &bad}}, "'region'");
    EXPECT_EQ(series.frames(), 1);
    EXPECT_EQ(series.entries().size(), 1u);
    EXPECT_EQ(filesIn(dir.path()), (std::vector<std::string>{"fe.pvd", "fe_000000.vtu"}));
    EXPECT_THROW(VtkSeries(dir.path(), "../escape"), std::invalid_argument);
    EXPECT_THROW(VtkSeries(dir.path(), ""), std::invalid_argument);
}

}  // namespace
}  // namespace catapult::fe
