#pragma once
/// The schema of the model file: one parameter table per XML element, the
/// single source of truth for reading, range checks, `catapult get` of an
/// absent attribute and the `catapult check` description.
///
/// Each attribute has a name, a dimension (from its display unit), a default
/// (taken from the spec struct it fills, so the defaults in spec.h and
/// subsystems/*.h are the reference values), an allowed range with open or
/// closed ends, and one line of meaning. A bare number is SI, except for
/// angles, which are in the attribute's display unit (degrees).
///
/// Attributes that map one-to-one onto a struct field are bound to it
/// (Binding<T>::fields); the few that do not (gear `name`, release element
/// `material`, `neck_diameter` and `pin_calibration`, `simulation@fidelity`,
/// the root `version`) are in the table too and read by hand in reader.cpp.
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "model/spec.h"
#include "model/units.h"

namespace catapult::schema {

enum class Kind {
    Real,     ///< a number with a unit
    Integer,  ///< a dimensionless whole number
    Choice,   ///< one word of a list
    Key,      ///< the `name` that tells repeated elements apart
    Text,     ///< a word kept as written (checked by its reader)
};

/// One end of an allowed range, SI.
struct Bound {
    double value = 0;
    bool open = false;  ///< strict: the value itself is excluded
};

struct Attribute {
    std::string name;
    Kind kind = Kind::Real;
    std::string unit;                  ///< display unit, "" for dimensionless
    units::Dimension dimension;        ///< of `unit`
    double default_value = 0;          ///< SI (Real, Integer)
    std::string default_choice;        ///< Choice
    bool required = false;             ///< no default: must be written
    Bound min{-std::numeric_limits<double>::infinity(), false};
    Bound max{std::numeric_limits<double>::infinity(), false};
    std::vector<std::string> choices;  ///< Choice, Key
    std::string meaning;
    /// The unit in words where it is not fixed but set by the context (a
    /// study file's bound is in its model path's unit); shown by the schema.
    std::string unit_note;
    /// The default in words where it is computed, not a value (a design
    /// variable's scale: a tenth of its range); shown by defaultText().
    std::string default_note;

    /// Unit of a number written without one: SI (""), angles in the display unit.
    std::string_view bareUnit() const;
    /// What is allowed: "(0, 1] m^2", "[30, 55] deg", "> 0", "steel | seed_replica".
    std::string allowed() const;
    /// The default as the user would write it ("0.0003 m^2", "reduced"), or "required".
    std::string defaultText() const;
};

struct Element {
    std::string name;
    std::string meaning;
    std::vector<Attribute> attributes;
    std::vector<std::string> children;  ///< allowed child elements
    bool repeated = false;              ///< may occur more than once in its parent
    bool keyed = false;                 ///< repeated copies are told apart by `name`

    const Attribute* attribute(std::string_view name) const;
    bool allowsChild(std::string_view name) const;
    std::vector<std::string> attributeNames() const;
};

/// The root element `catapult_model`.
const Element& root();
/// The element table called `name` (element names are unique in the file
/// format), or nullptr.
const Element* find(std::string_view name);
/// Every element table, the root first, parents before their children.
const std::vector<const Element*>& elements();

// Typed readers of one attribute's text. They throw units::ValueError with
// the reason ("-3e-4 m^2 is not > 0"); the caller adds file, line and element.

/// SI value: the unit's dimension and the range are checked.
double readReal(const Attribute& a, std::string_view text);
/// A whole number in range.
int readInteger(const Attribute& a, std::string_view text);
/// One of the choices (for Choice and Key).
std::string readChoice(const Attribute& a, std::string_view text);
/// Whichever of the three the attribute's kind calls for.
void validate(const Attribute& a, std::string_view text);

/// "; did you mean 'orifice_area'? allowed: piston_area, stroke, ..." for an
/// unknown `word` (element names are shown as <tags> when `tags`).
std::string suggest(std::string_view word, const std::vector<std::string>& allowed, bool tags = false);

/// One row of the aerodynamic table (aircraft/aero/point), SI.
struct AeroPoint {
    double alpha = 0, CL = 0, CD = 0, Cm = 0;
};

/// One row of a tyre's measured or FE-calibrated load–deflection curve
/// (gear/tyre/load_point), SI.
struct TyreLoadPoint {
    double deflection = 0, load = 0;
};

/// One row of the release element's backbone (holdback/release_element/
/// pull_point): the FE pin's own elongation and pull on monotonic loading, SI.
struct ReleasePullPoint {
    double elongation = 0, force = 0;
};

/// One row of the release element's fracture elongations
/// (holdback/release_element/fracture_point), SI.
struct ReleaseFracturePoint {
    double fracture_strain = 0, elongation = 0;
};

/// Where a bound attribute's value goes in its struct.
template <class T>
using Member = std::variant<double T::*, int T::*, double& (*)(T&)>;

template <class T>
struct Field {
    std::size_t attribute = 0;  ///< index into Binding<T>::element.attributes
    Member<T> member;
};

/// An element's table and the struct T it fills.
template <class T>
struct Binding {
    Element element;
    T defaults{};                  ///< T with every schema default in it
    std::vector<Field<T>> fields;  ///< the attributes stored straight into T
};

template <class T>
const Binding<T>& binding();
template <> const Binding<ModelSpec>& binding<ModelSpec>();
template <> const Binding<AircraftSpec>& binding<AircraftSpec>();
template <> const Binding<AeroParams>& binding<AeroParams>();
template <> const Binding<AeroPoint>& binding<AeroPoint>();
template <> const Binding<TyreLoadPoint>& binding<TyreLoadPoint>();
template <> const Binding<TailBumperParams>& binding<TailBumperParams>();
template <> const Binding<FeTyreSpec>& binding<FeTyreSpec>();
template <> const Binding<fe::MooneyRivlinParams>& binding<fe::MooneyRivlinParams>();
template <> const Binding<BeadRubberSpec>& binding<BeadRubberSpec>();
template <> const Binding<fe::MembraneMaterial>& binding<fe::MembraneMaterial>();
template <> const Binding<EngineParams>& binding<EngineParams>();
template <> const Binding<GearSpec>& binding<GearSpec>();
template <> const Binding<OleoStrutParams>& binding<OleoStrutParams>();
template <> const Binding<AnalyticTyreParams>& binding<AnalyticTyreParams>();
template <> const Binding<LaunchBarSpec>& binding<LaunchBarSpec>();
template <> const Binding<HoldbackSpec>& binding<HoldbackSpec>();
template <> const Binding<ReleaseElementParams>& binding<ReleaseElementParams>();
template <> const Binding<ReleasePullPoint>& binding<ReleasePullPoint>();
template <> const Binding<ReleaseFracturePoint>& binding<ReleaseFracturePoint>();
template <> const Binding<CatapultSpec>& binding<CatapultSpec>();
template <> const Binding<LinearMotorParams>& binding<LinearMotorParams>();
template <> const Binding<ThrustProfileParams>& binding<ThrustProfileParams>();
template <> const Binding<ShuttleBrakeParams>& binding<ShuttleBrakeParams>();
template <> const Binding<DeckSpec>& binding<DeckSpec>();
template <> const Binding<SimulationSpec>& binding<SimulationSpec>();

/// The release element as its `material` (steel | seed_replica) makes it,
/// before explicit attributes override density, E, nu, yield, ultimate,
/// hardening. Throws units::ValueError for an unknown material.
ReleaseElementParams releaseElementDefaults(std::string_view material);
/// Default (SI) of release element attribute `attribute` for `material`.
double releaseElementDefault(std::string_view material, std::string_view attribute);

/// Neck area of a round neck of diameter d: A = π·d²/4 (m², m).
double neckArea(double diameter);

}  // namespace catapult::schema
