#pragma once
/// VTK output of FE meshes for ParaView (interfaces.md, `--vtk`): one XML
/// unstructured grid (.vtu) per mesh and output time, and a .pvd collection
/// listing them with their times.
///
/// A .vtu holds the points, the cells (hexahedra, VTK type 12, then quads,
/// VTK type 9, in that order), and any point data (vectors such as
/// displacement and velocity, scalars) and cell data (scalars, one value per
/// cell in the same order). The FE engine's hexahedron numbering (0–3 at
/// ζ = −1, 4–7 at ζ = +1, anticlockwise about +ζ) is VTK's, so the
/// connectivity is written as it is. Values are written as they are given
/// (SI: m, m/s, ...); ParaView shows them unitless.
///
/// Encodings: ASCII, every double with 17 significant digits (it reads back
/// bit for bit), or inline base64 binary (format="binary"): per array a
/// UInt32 byte count encoded on its own, then the raw native-order bytes
/// encoded; byte_order states the host's order. Base64 is exact too, and
/// smaller: a double takes 10.7 characters against up to 24 in ASCII (small
/// connectivity integers are about even).
///
/// Every file is written to `<path>.tmp` and renamed onto `<path>`, so a
/// reader (or a killed run) never sees a half-written file.
#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace catapult::fe {

/// A vector per point (e.g. "displacement", m; "velocity", m/s).
struct VtkVectorField {
    std::string name;
    std::vector<Eigen::Vector3d> values;
};

/// A scalar per point or per cell (e.g. "region", "mass").
struct VtkScalarField {
    std::string name;
    std::vector<double> values;
};

/// One unstructured grid. Keep one per mesh and update points and fields at
/// each output: the connectivity is not copied again.
struct VtkGrid {
    std::vector<Eigen::Vector3d> points;         ///< positions, m
    std::vector<std::array<int, 8>> hexahedra;   ///< VTK_HEXAHEDRON (12)
    std::vector<std::array<int, 4>> quads;       ///< VTK_QUAD (9)
    std::vector<VtkVectorField> point_vectors;   ///< one value per point each
    std::vector<VtkScalarField> point_scalars;   ///< one value per point each
    /// One value per cell each: hexahedra first, then quads.
    std::vector<VtkScalarField> cell_scalars;
};

enum class VtkEncoding {
    Ascii,   ///< format="ascii", 17 significant digits
    Base64,  ///< format="binary", inline base64
};

/// The .vtu text of a grid. Throws std::invalid_argument when a field's size
/// does not match the points or cells (naming the field), a connectivity
/// index is outside the points, or a name is empty.
std::string vtuText(const VtkGrid& grid, VtkEncoding encoding = VtkEncoding::Base64);

/// Writes vtuText(grid) to `path` through a temporary file and a rename.
/// Throws std::invalid_argument as vtuText, std::runtime_error when the file
/// cannot be written (naming it).
void writeVtu(const std::filesystem::path& path, const VtkGrid& grid,
              VtkEncoding encoding = VtkEncoding::Base64);

/// One data set of a collection: `file` (relative to the .pvd) holds part
/// `part` at time `time` (s).
struct PvdEntry {
    double time = 0;
    int part = 0;
    std::string part_name;  ///< shown as the block name by ParaView
    std::string file;
};

/// The .pvd text listing the entries in the order given.
std::string pvdText(const std::vector<PvdEntry>& entries);

/// Writes pvdText(entries) to `path` through a temporary file and a rename.
void writePvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries);

/// A named mesh of one output time; `grid` must outlive the call it is passed to.
struct VtkPart {
    std::string name;  ///< letters, digits, '_', '-' or '.'; empty for a one-part series
    const VtkGrid* grid = nullptr;
};

/// A time series in one folder: `<name>.pvd` and, per output time and part,
/// `<name>_<part>_<frame>.vtu` (`<name>_<frame>.vtu` for an unnamed part),
/// frame counting outputs from 0 in six digits. The .pvd is rewritten after
/// every frame, so it is complete whenever the run stops; parts are numbered
/// in the order they first appear.
class VtkSeries final {
public:
    /// Creates `directory` if needed. Throws std::invalid_argument for an
    /// empty or unsafe name (same characters as part names).
    VtkSeries(std::filesystem::path directory, std::string name,
              VtkEncoding encoding = VtkEncoding::Base64);

    /// Writes one output time: the parts' .vtu files, then the .pvd. Throws
    /// std::invalid_argument if `time` is not finite or not after the
    /// previous frame's, for a null grid or an unsafe or repeated part name.
    void writeFrame(double time, const std::vector<VtkPart>& parts);
    /// One unnamed part.
    void writeFrame(double time, const VtkGrid& grid);

    const std::vector<PvdEntry>& entries() const { return entries_; }
    std::filesystem::path pvdPath() const { return directory_ / (name_ + ".pvd"); }
    int frames() const { return frames_; }

private:
    std::filesystem::path directory_;
    std::string name_;
    VtkEncoding encoding_;
    std::vector<PvdEntry> entries_;
    std::map<std::string, int> part_index_;
    int frames_ = 0;
    double last_time_ = 0;
};

}  // namespace catapult::fe
