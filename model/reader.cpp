// Reading a model document into a validated ModelSpec (reader.h).
#include <cctype>
#include <map>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <utility>

#include <tinyxml2.h>

#include "model/fe_pin.h"
#include "model/reader.h"
#include "model/schema.h"
#include "subsystems/fe/tyre_mesh.h"
#include "model/units.h"

namespace catapult {
namespace {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

std::string_view trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return s;
}

std::string joinChoices(const std::vector<std::string>& words, std::string_view sep) {
    std::string out;
    for (const std::string& w : words) out += (out.empty() ? "" : std::string(sep)) + w;
    return out;
}

// --- Naming elements in messages ----------------------------------------

// `<gear name="nose">` for a keyed element, `<oleo>` otherwise.
std::string tag(const XMLElement& e) {
    const schema::Element* s = schema::find(e.Name());
    const char* key = e.Attribute("name");
    if (s && s->keyed && key) return "<" + std::string(e.Name()) + " name=\"" + key + "\">";
    return "<" + std::string(e.Name()) + ">";
}

// The element and its ancestors below the root: `<gear name="nose"><oleo>`.
std::string label(const XMLElement& e) {
    std::string out;
    for (const XMLElement* p = &e; p; p = p->Parent() ? p->Parent()->ToElement() : nullptr) {
        if (!p->Parent() || !p->Parent()->ToElement()) {
            if (p == &e) out = tag(*p);  // the root itself
            break;
        }
        out = tag(*p) + out;
    }
    return out;
}

// The element that may contain `child` according to the schema ("" if none).
std::string parentOf(std::string_view child) {
    for (const schema::Element* e : schema::elements())
        if (e->allowsChild(child)) return e->name;
    return {};
}

// --- Reading ----------------------------------------------------------------

// Typed, unit-checked readers of one element's attributes; errors carry the
// file, the attribute's line and the element.
class ElementReader {
public:
    ElementReader(const ModelDocument& doc, const XMLElement& e, const schema::Element& spec)
        : doc_(doc), e_(e), spec_(spec) {}

    std::optional<double> real(const std::string& name) const {
        return read(name, [](const schema::Attribute& a, const char* v) { return schema::readReal(a, v); });
    }
    std::optional<int> integer(const std::string& name) const {
        return read(name, [](const schema::Attribute& a, const char* v) { return schema::readInteger(a, v); });
    }
    std::optional<std::string> choice(const std::string& name) const {
        return read(name, [](const schema::Attribute& a, const char* v) { return schema::readChoice(a, v); });
    }

    // Stores every attribute bound to a field of T; checks required ones.
    template <class T>
    void fill(T& target) const {
        const schema::Binding<T>& b = schema::binding<T>();
        for (const schema::Field<T>& f : b.fields) {
            const std::string& name = b.element.attributes[f.attribute].name;
            if (const auto* m = std::get_if<int T::*>(&f.member)) {
                if (const auto v = integer(name)) target.**m = *v;
            } else if (const auto v = real(name)) {
                if (const auto* d = std::get_if<double T::*>(&f.member)) target.**d = *v;
                else std::get<double& (*)(T&)>(f.member)(target) = *v;
            }
        }
    }

    // Line of attribute `name` if written, else of the element.
    int line(const char* name = nullptr) const {
        const XMLAttribute* a = name ? e_.FindAttribute(name) : nullptr;
        return a ? a->GetLineNum() : e_.GetLineNum();
    }

    [[noreturn]] void fail(int line, const std::string& detail) const { throw InputError(doc_.name(), line, detail); }

private:
    template <class F>
    auto read(const std::string& name, F parse) const -> std::optional<decltype(parse(std::declval<const schema::Attribute&>(), ""))> {
        const schema::Attribute* a = spec_.attribute(name);
        if (!a) throw std::logic_error("schema of <" + spec_.name + "> has no attribute '" + name + "'");
        const XMLAttribute* x = e_.FindAttribute(name.c_str());
        if (!x) {
            if (a->required) {
                fail(e_.GetLineNum(), label(e_) + " attribute '" + name + "' is required (" + a->meaning +
                                          "; allowed " + a->allowed() + ")");
            }
            return std::nullopt;
        }
        try {
            return parse(*a, x->Value());
        } catch (const units::ValueError& err) {
            fail(x->GetLineNum(), label(e_) + " attribute '" + name + "': " + err.what());
        }
    }

    const ModelDocument& doc_;
    const XMLElement& e_;
    const schema::Element& spec_;
};

// Unknown elements and attributes, misplaced and duplicate elements, and
// stray text are errors before anything is read.
void checkStructure(const ModelDocument& doc, const XMLElement& e, const schema::Element& spec) {
    for (const XMLAttribute* a = e.FirstAttribute(); a; a = a->Next()) {
        if (spec.attribute(a->Name())) continue;
        // Namespace declarations and the schema instance's attributes (an
        // editor's xsi:noNamespaceSchemaLocation="catapult-model.xsd") are
        // XML's, not the model's.
        const std::string_view name = a->Name();
        if (name.substr(0, 5) == "xmlns" || name.substr(0, 4) == "xsi:") continue;
        throw InputError(doc.name(), a->GetLineNum(),
                         label(e) + " unknown attribute '" + a->Name() + "'" +
                             schema::suggest(a->Name(), spec.attributeNames()));
    }
    std::map<std::string, const XMLElement*> seen;
    for (const XMLNode* n = e.FirstChild(); n; n = n->NextSibling()) {
        if (const auto* text = n->ToText()) {
            const std::string_view t = trim(text->Value());
            if (t.empty()) continue;
            throw InputError(doc.name(), text->GetLineNum(),
                             label(e) + " contains text '" + std::string(t.substr(0, 40)) +
                                 "'; model elements carry attributes only");
        }
        const XMLElement* c = n->ToElement();
        if (!c) continue;  // comments
        const std::string name = c->Name();
        if (!spec.allowsChild(name)) {
            const std::string home = parentOf(name);
            const std::string where = schema::find(name) && !home.empty() ? " (it belongs in <" + home + ">)" : "";
            throw InputError(doc.name(), c->GetLineNum(),
                             (schema::find(name) ? "element <" + name + "> is not allowed in "
                                                 : "unknown element <" + name + "> in ") +
                                 label(e) + where + schema::suggest(name, spec.children, true));
        }
        const schema::Element& child = *schema::find(name);
        if (!child.repeated) {
            if (const auto first = seen.find(name); first != seen.end()) {
                throw InputError(doc.name(), c->GetLineNum(),
                                 "duplicate " + label(*c) + " (first at line " +
                                     std::to_string(first->second->GetLineNum()) + "); it may appear only once");
            }
            seen.emplace(name, c);
        }
        checkStructure(doc, *c, child);
    }
}

const XMLElement* child(const XMLElement* parent, const char* name) {
    return parent ? parent->FirstChildElement(name) : nullptr;
}

// The elements the cross-field checks point at.
struct Places {
    const XMLElement* root = nullptr;
    const XMLElement* aircraft = nullptr;
    // In ModelSpec::gears order; a missing <fe> or <bead_rubber> is named by its parent.
    std::vector<const XMLElement*> gears, oleos, tyres, fes, bead_rubbers;
    const XMLElement* release = nullptr;
    const XMLElement* fe_pin = nullptr;  // <fe_pin>, else the release element
    const XMLElement* catapult = nullptr;
    const XMLElement* deck = nullptr;
    const XMLElement* simulation = nullptr;
};

class ModelReader {
public:
    explicit ModelReader(const ModelDocument& doc) : doc_(doc) {}

    ModelSpec read() {
        const XMLElement* root = doc_.xml().RootElement();
        at_.root = root;
        checkStructure(doc_, *root, schema::root());
        ElementReader(doc_, *root, schema::root()).real("version");

        ModelSpec m;
        m.source = doc_.name();
        readAircraft(child(root, "aircraft"), m.aircraft);
        readGears(root, m.gears);
        m.launch_bar = read<LaunchBarSpec>(child(root, "launch_bar"));
        readHoldback(child(root, "holdback"), m.holdback);
        readCatapult(child(root, "catapult"), m.catapult);
        at_.deck = child(root, "deck");
        m.deck = read<DeckSpec>(at_.deck);
        readSimulation(child(root, "simulation"), m.simulation);
        shiftToCg(m);
        checkConsistency(m);
        return m;
    }

private:
    // The CG aircraft@cg_x ahead of the reference point the body positions
    // are given from: every one of them, and the bow's distance, from the CG.
    static void shiftToCg(ModelSpec& m) {
        const double d = m.aircraft.cg_x;
        if (d == 0) return;
        for (GearSpec& g : m.gears) g.x -= d;
        m.aircraft.engine.x -= d;
        m.aircraft.tail_bumper.x -= d;
        m.aircraft.aero.ref_x = -d;
        m.deck.bow_x -= d;
    }

    template <class T>
    T read(const XMLElement* e) const {
        T t = schema::binding<T>().defaults;
        if (e) reader<T>(*e).fill(t);
        return t;
    }

    template <class T>
    ElementReader reader(const XMLElement& e) const {
        return ElementReader(doc_, e, schema::binding<T>().element);
    }

    void readAircraft(const XMLElement* e, AircraftSpec& a) {
        at_.aircraft = e;
        a = read<AircraftSpec>(e);
        const XMLElement* aero = child(e, "aero");
        a.aero = read<AeroParams>(aero);
        a.engine = read<EngineParams>(child(e, "engine"));
        if (const XMLElement* tb = child(e, "tail_bumper")) {
            a.tail_bumper = read<TailBumperParams>(tb);
            a.tail_bumper.present = true;
        }

        AeroTable& table = a.aero.table;
        const XMLElement* previous = nullptr;
        for (const XMLElement* p = child(aero, "point"); p; p = p->NextSiblingElement("point")) {
            const schema::AeroPoint row = read<schema::AeroPoint>(p);
            if (previous && !(row.alpha > table.alpha.back())) {
                reader<schema::AeroPoint>(*p).fail(
                    p->GetLineNum(), label(*p) + " attribute 'alpha': " + std::string(trim(p->Attribute("alpha"))) +
                                         " is not greater than the previous row's " +
                                         std::string(trim(previous->Attribute("alpha"))) + " (line " +
                                         std::to_string(previous->GetLineNum()) + "); alpha must increase strictly");
            }
            table.alpha.push_back(row.alpha);
            table.CL.push_back(row.CL);
            table.CD.push_back(row.CD);
            table.Cm.push_back(row.Cm);
            previous = p;
        }
        if (table.alpha.size() < 2) {
            const XMLElement* where = aero ? aero : e ? e : at_.root;
            throw InputError(doc_.name(), where->GetLineNum(),
                             "<aircraft><aero> needs at least 2 <point alpha=... CL=... CD=... Cm=.../> rows, found " +
                                 std::to_string(table.alpha.size()));
        }
    }

    // The optional load–deflection rows of a tyre.
    void readTyreCurve(const XMLElement* tyre, AnalyticTyreParams& t) {
        if (!tyre) return;
        const XMLElement* previous = nullptr;
        for (const XMLElement* p = child(tyre, "load_point"); p; p = p->NextSiblingElement("load_point")) {
            const schema::TyreLoadPoint row = read<schema::TyreLoadPoint>(p);
            if (previous && !(row.deflection > t.table_deflection.back())) {
                reader<schema::TyreLoadPoint>(*p).fail(
                    p->GetLineNum(), label(*p) + " attribute 'deflection': " + std::string(trim(p->Attribute("deflection"))) +
                                         " is not greater than the previous row's " +
                                         std::string(trim(previous->Attribute("deflection"))) + " (line " +
                                         std::to_string(previous->GetLineNum()) + "); deflection must increase strictly");
            }
            if (previous && row.load < t.table_load.back()) {
                reader<schema::TyreLoadPoint>(*p).fail(
                    p->GetLineNum(), label(*p) + " attribute 'load': " + std::string(trim(p->Attribute("load"))) +
                                         " is less than the previous row's " + std::string(trim(previous->Attribute("load"))) +
                                         " (line " + std::to_string(previous->GetLineNum()) + "); load must not decrease with deflection");
            }
            t.table_deflection.push_back(row.deflection);
            t.table_load.push_back(row.load);
            previous = p;
        }
        if (t.table_deflection.size() == 1)
            throw InputError(doc_.name(), previous->GetLineNum(),
                             label(*previous) + " is the only row; a load-deflection curve needs at least 2 <load_point deflection=... load=.../> rows");
    }

    // "<pull_point> rows" failures share their wording with <load_point>'s.
    template <class Row>
    [[noreturn]] void rowFail(const XMLElement& p, const char* attribute, const std::string& detail) const {
        reader<Row>(p).fail(p.GetLineNum(), label(p) + " attribute '" + attribute + "': " +
                                                std::string(trim(p.Attribute(attribute))) + " " + detail);
    }

    // The release element's optional calibration rows (the FE pin's backbone
    // and fracture elongations, catapult calibrate): both or neither.
    void readReleaseRows(const XMLElement& release, ReleaseElementParams& e) {
        using Pull = schema::ReleasePullPoint;
        using Fracture = schema::ReleaseFracturePoint;
        const XMLElement* previous = nullptr;
        for (const XMLElement* p = child(&release, "pull_point"); p; p = p->NextSiblingElement("pull_point")) {
            const Pull row = read<Pull>(p);
            if (!previous && row.elongation != 0.0)
                rowFail<Pull>(*p, "elongation", "is not 0; the first row is the unloaded pin (0 mm, 0 kN)");
            if (!previous && row.force != 0.0)
                rowFail<Pull>(*p, "force", "is not 0; the first row is the unloaded pin (0 mm, 0 kN)");
            if (previous && !(row.elongation > e.pull_elongation.back()))
                rowFail<Pull>(*p, "elongation",
                              "is not greater than the previous row's " + std::string(trim(previous->Attribute("elongation"))) +
                                  " (line " + std::to_string(previous->GetLineNum()) + "); elongation must increase strictly");
            if (previous) {
                // The series law d = u + F/k_bar has one solution only if the
                // backbone never falls faster than the bar stiffens.
                const double slope = (row.force - e.pull_force.back()) / (row.elongation - e.pull_elongation.back());
                if (!(slope > -e.bar_stiffness))
                    rowFail<Pull>(*p, "force",
                                  "falls from the previous row's " + std::string(trim(previous->Attribute("force"))) + " (line " +
                                      std::to_string(previous->GetLineNum()) + ") at " + units::format(-slope, "kN/mm", 4) +
                                      ", faster than the holdback's bar_stiffness " + units::format(e.bar_stiffness, "kN/mm", 4) +
                                      "; the holdback would snap through");
            }
            e.pull_elongation.push_back(row.elongation);
            e.pull_force.push_back(row.force);
            previous = p;
        }
        const XMLElement* last_pull = previous;
        if (e.pull_elongation.size() == 1)
            throw InputError(doc_.name(), previous->GetLineNum(),
                             label(*previous) + " is the only row; a backbone needs at least 2 <pull_point elongation=... force=.../> rows");
        if (e.pull_force.size() >= 2 && !(e.pull_force[1] > 0.0))
            rowFail<Pull>(*release.FirstChildElement("pull_point")->NextSiblingElement("pull_point"), "force",
                          "is not > 0; the backbone must rise from the origin (its slope there is the elastic unloading's)");
        previous = nullptr;
        for (const XMLElement* p = child(&release, "fracture_point"); p; p = p->NextSiblingElement("fracture_point")) {
            const Fracture row = read<Fracture>(p);
            if (previous && !(row.fracture_strain > e.fracture_strain_row.back()))
                rowFail<Fracture>(*p, "fracture_strain",
                                  "is not greater than the previous row's " + std::string(trim(previous->Attribute("fracture_strain"))) +
                                      " (line " + std::to_string(previous->GetLineNum()) + "); fracture_strain must increase strictly");
            if (previous && !(row.elongation > e.fracture_elongation_row.back()))
                rowFail<Fracture>(*p, "elongation",
                                  "is not greater than the previous row's " + std::string(trim(previous->Attribute("elongation"))) +
                                      " (line " + std::to_string(previous->GetLineNum()) + "); a tougher pin must stretch further");
            e.fracture_strain_row.push_back(row.fracture_strain);
            e.fracture_elongation_row.push_back(row.elongation);
            previous = p;
        }
        if (last_pull && !previous)
            throw InputError(doc_.name(), last_pull->GetLineNum(),
                             label(release) + " has <pull_point> rows but no <fracture_point fracture_strain=... elongation=.../> "
                                              "row; the calibrated element needs both (catapult calibrate writes them)");
        if (previous && !last_pull)
            throw InputError(doc_.name(), previous->GetLineNum(),
                             label(release) + " has <fracture_point> rows but no <pull_point elongation=... force=.../> "
                                              "rows; the calibrated element needs both (catapult calibrate writes them)");
    }

    void readGears(const XMLElement* root, std::vector<GearSpec>& gears) {
        const schema::Element& spec = schema::binding<GearSpec>().element;
        const std::vector<std::string>& names = spec.attribute("name")->choices;
        std::map<std::string, const XMLElement*> by_name;
        for (const XMLElement* g = root->FirstChildElement("gear"); g; g = g->NextSiblingElement("gear")) {
            const auto key = ElementReader(doc_, *g, spec).choice("name");
            if (const auto first = by_name.find(*key); first != by_name.end()) {
                throw InputError(doc_.name(), g->GetLineNum(),
                                 "duplicate " + tag(*g) + " (first at line " +
                                     std::to_string(first->second->GetLineNum()) + "); the model needs each of " +
                                     joinChoices(names, ", ") + " exactly once");
            }
            by_name.emplace(*key, g);
        }
        for (const std::string& name : names) {
            const auto found = by_name.find(name);
            if (found == by_name.end()) {
                throw InputError(doc_.name(), root->GetLineNum(),
                                 "missing <gear name=\"" + name + "\">; the model needs each of " +
                                     joinChoices(names, ", ") + " exactly once");
            }
            const XMLElement* g = found->second;
            GearSpec gear = read<GearSpec>(g);
            gear.name = name;
            const XMLElement* oleo = child(g, "oleo");
            const XMLElement* tyre = child(g, "tyre");
            gear.oleo = read<OleoStrutParams>(oleo);
            gear.tyre = read<AnalyticTyreParams>(tyre);
            readTyreCurve(tyre, gear.tyre);
            if (const XMLElement* fe = child(tyre, "fe")) {
                gear.fe_tyre = read<FeTyreSpec>(fe);
                gear.fe_tyre.rubber = read<fe::MooneyRivlinParams>(child(fe, "rubber"));
                gear.fe_tyre.fabric = read<fe::MembraneMaterial>(child(fe, "fabric"));
                gear.fe_tyre.bead_rubber = read<BeadRubberSpec>(child(fe, "bead_rubber"));
            }
            // The FE mesh keeps the written outer radius; a calibrated curve's
            // rows count from its own (inflated) radius, the analytic tyre's.
            gear.fe_tyre.mesh_outer_radius = gear.tyre.outer_radius;
            if (gear.tyre.load_radius > 0) gear.tyre.outer_radius = gear.tyre.load_radius;
            gears.push_back(std::move(gear));
            at_.gears.push_back(g);
            at_.oleos.push_back(oleo ? oleo : g);
            at_.tyres.push_back(tyre ? tyre : g);
            const XMLElement* fe = tyre ? child(tyre, "fe") : nullptr;
            at_.fes.push_back(fe ? fe : at_.tyres.back());
            const XMLElement* bead = fe ? child(fe, "bead_rubber") : nullptr;
            at_.bead_rubbers.push_back(bead ? bead : at_.fes.back());
        }
    }

    // The rim's flanges must fit inside the tyre's section: their round top
    // above the seat, below the tread's inside; both flanges within the
    // section width.
    void checkRimFlanges(const ModelSpec& m, std::size_t i) const {
        const GearSpec& g = m.gears[i];
        const FeTyreSpec& f = g.fe_tyre;
        if (f.flange_height <= 0) return;
        auto mm = [](double v) { return units::format(v, "mm"); };
        if (!(f.flange_height > 0.5 * f.flange_thickness))
            fail(at_.fes[i], "flange_height",
                 "flange_height " + mm(f.flange_height) + " is not above half the flange_thickness (" +
                     mm(0.5 * f.flange_thickness) + ", the flange's rounded top); allowed: 0 (no rim contact) or more");
        const double section = f.mesh_outer_radius - g.tyre.rim_radius;
        if (!(f.flange_height < section - f.tread_thickness))
            fail(at_.fes[i], "flange_height",
                 "flange_height " + mm(f.flange_height) + " is not below the tread's inside (section height " +
                     mm(section) + " less tread_thickness " + mm(f.tread_thickness) +
                     "): the flanges would stand higher than the tyre's section");
        fe::TyreGeometry geometry;  // the FE mesh's own rule for the rim width
        geometry.rim_width = f.rim_width;
        geometry.section_width = g.tyre.section_width;
        const double b = fe::rimWidth(geometry);
        if (!(b + 2 * f.flange_thickness < g.tyre.section_width))
            fail(at_.fes[i], "flange_thickness",
                 "rim_width " + mm(b) + " plus two flanges of " + mm(f.flange_thickness) + " is not < section_width " +
                     mm(g.tyre.section_width) + ": the rim contour does not fit inside the tyre");
    }

    // The bead region within the lower half of the section, and its rubber
    // at least as stiff as the tread's (it holds the sidewall's root).
    void checkBeadRegion(const ModelSpec& m, std::size_t i) const {
        const GearSpec& g = m.gears[i];
        const FeTyreSpec& f = g.fe_tyre;
        if (f.bead_height <= 0) return;
        const double section = f.mesh_outer_radius - g.tyre.rim_radius;
        if (!(f.bead_height < 0.5 * section))
            fail(at_.fes[i], "bead_height",
                 "bead_height " + units::format(f.bead_height, "mm") + " is not below half the section height (" +
                     units::format(0.5 * section, "mm") + "): the bead region is the sidewall's root, not the sidewall");
        const double G_bead = 2 * (f.bead_rubber.A + f.bead_rubber.B), G = 2 * (f.rubber.A + f.rubber.B);
        if (!(G_bead >= G))
            fail(at_.bead_rubbers[i], "A",
                 "A " + units::format(f.bead_rubber.A, "MPa") + " and B " + units::format(f.bead_rubber.B, "MPa") +
                     " give a shear modulus 2(A + B) = " + units::format(G_bead, "MPa") +
                     " weaker than the tread <rubber>'s " + units::format(G, "MPa") +
                     "; allowed: a bead region at least as stiff as the tread");
    }

    void readHoldback(const XMLElement* e, HoldbackSpec& h) {
        h = read<HoldbackSpec>(e);
        const XMLElement* r = child(e, "release_element");
        at_.release = r ? r : e;
        std::string material = schema::binding<ReleaseElementParams>().element.attribute("material")->default_choice;
        std::optional<double> diameter;
        if (r) {
            const ElementReader er = reader<ReleaseElementParams>(*r);
            material = er.choice("material").value_or(material);
            diameter = er.real("neck_diameter");
        }
        ReleaseElementParams p = schema::releaseElementDefaults(material);
        p.bar_stiffness = h.element.bar_stiffness;
        if (r) reader<ReleaseElementParams>(*r).fill(p);
        if (diameter) p.neck_area = schema::neckArea(*diameter);
        if (r) {
            readReleaseRows(*r, p);
            if (const XMLAttribute* a = r->FindAttribute("pin_calibration")) {
                const std::string v(trim(a->Value()));
                const bool hex = v.size() == 16 && v.find_first_not_of("0123456789abcdef") == std::string::npos;
                if (!hex)
                    throw InputError(doc_.name(), a->GetLineNum(),
                                     label(*r) + " attribute 'pin_calibration': '" + v +
                                         "' is not 16 lower-case hex digits (the FE pin's hash that catapult calibrate writes)");
                h.pin_calibration = v;
            }
        }
        h.element = p;
        const XMLElement* pin = r ? child(r, "fe_pin") : nullptr;
        at_.fe_pin = pin ? pin : at_.release;
        if (pin) {
            h.fe_pin = read<FePinSpec>(pin);
            const std::optional<std::string> section = reader<FePinSpec>(*pin).choice("section");
            h.fe_pin.quarter = section.value_or("quarter") == "quarter";
        }
    }

    void readCatapult(const XMLElement* e, CatapultSpec& c) {
        at_.catapult = e;
        c = read<CatapultSpec>(e);
        c.motor = read<LinearMotorParams>(child(e, "motor"));
        c.profile = read<ThrustProfileParams>(child(e, "profile"));
        c.brake = read<ShuttleBrakeParams>(child(e, "brake"));
    }

    void readSimulation(const XMLElement* e, SimulationSpec& s) {
        at_.simulation = e;
        s = read<SimulationSpec>(e);
        const std::optional<std::string> fidelity = e ? reader<SimulationSpec>(*e).choice("fidelity") : std::nullopt;
        const std::string f = fidelity.value_or(schema::binding<SimulationSpec>().element.attribute("fidelity")->default_choice);
        s.fidelity = f == "full" ? Fidelity::Full : Fidelity::Reduced;
        const std::optional<std::string> sub = e ? reader<SimulationSpec>(*e).choice("fe_subcycling") : std::nullopt;
        s.fe_subcycle_beads =
            sub.value_or(schema::binding<SimulationSpec>().element.attribute("fe_subcycling")->default_choice) == "beads";
    }

    // --- Cross-field rules ------------------------------------------------

    // "0.3 m" for a value of `element`'s attribute in its display unit.
    static std::string show(std::string_view element, const std::string& attribute, double si) {
        return units::format(si, schema::find(element)->attribute(attribute)->unit);
    }

    [[noreturn]] void fail(const XMLElement* e, const char* attribute, const std::string& detail) const {
        const XMLElement* where = e ? e : at_.root;
        const XMLAttribute* a = attribute ? where->FindAttribute(attribute) : nullptr;
        throw InputError(doc_.name(), a ? a->GetLineNum() : where->GetLineNum(), label(*where) + " " + detail);
    }

    // The FE pin's mesh and material, whatever the fidelity (a bad pin is a
    // bad model): their own checks name the attribute ("pin: bar_diameter =
    // ..."), which is on <release_element> (the neck, the material) or on
    // <fe_pin> (the rest).
    void checkFePin(const ModelSpec& m) const {
        const fe::FePinParams p = fePinParams(m);
        try {
            fe::makePinMesh(p.geometry);
            fe::ElastoPlastic material(p.material);
        } catch (const std::invalid_argument& e) {
            const std::string what = e.what();
            const std::size_t colon = what.find(": "), equals = what.find(" =");
            std::string attribute;
            if (colon != std::string::npos && equals != std::string::npos && equals > colon)
                attribute = what.substr(colon + 2, equals - colon - 2);
            const bool on_release =
                schema::binding<ReleaseElementParams>().element.attribute(attribute) != nullptr ||
                attribute == "neck_diameter";
            const XMLElement* where = on_release ? at_.release : at_.fe_pin;
            fail(where, attribute.empty() ? nullptr : attribute.c_str(), what);
        }
    }

    void checkConsistency(const ModelSpec& m) const {
        for (std::size_t i = 0; i < m.gears.size(); ++i) {
            const GearSpec& g = m.gears[i];
            const OleoStrutParams& o = g.oleo;
            const AnalyticTyreParams& t = g.tyre;
            // Against outer_radius as written (a calibrated tyre's analytic
            // radius is its load_radius, the FE mesh's the written one).
            if (!(t.rim_radius < g.fe_tyre.mesh_outer_radius)) {
                fail(at_.tyres[i], "rim_radius",
                     "rim_radius " + show("tyre", "rim_radius", t.rim_radius) + " is not < outer_radius " +
                         show("tyre", "outer_radius", g.fe_tyre.mesh_outer_radius) + "; the rim must fit inside the tyre");
            }
            if (g.wheels == 2 && g.wheel_spacing < t.section_width) {
                fail(at_.gears[i], "wheel_spacing",
                     "wheel_spacing " + show("gear", "wheel_spacing", g.wheel_spacing) +
                         " is less than the tyre section_width " + show("tyre", "section_width", t.section_width) +
                         "; twin wheels would overlap");
            }
            if (o.V0_high > 0 && !(o.p0_high > o.p0)) {
                fail(at_.oleos[i], "p0_high",
                     "p0_high " + show("oleo", "p0_high", o.p0_high) + " is not > p0 " + show("oleo", "p0", o.p0) +
                         " although V0_high " + show("oleo", "V0_high", o.V0_high) +
                         " > 0; a second stage needs the higher precharge (V0_high = 0 for a single stage)");
            }
            if (!(o.p0 > o.p_atm)) {
                fail(at_.oleos[i], "p0",
                     "p0 " + show("oleo", "p0", o.p0) + " is not > p_atm " + show("oleo", "p_atm", o.p_atm) +
                         "; p0 is the absolute gas pressure, which must exceed atmospheric to extend the strut");
            }
            // The gas must not be compressed to nothing inside the stroke: the
            // whole gas volume (both chambers) must exceed the swept volume.
            const double swept = o.piston_area * o.stroke;
            if (!(o.V0 + o.V0_high > swept)) {
                const bool two = o.V0_high > 0;
                fail(at_.oleos[i], two ? "V0_high" : "V0",
                     std::string(two ? "V0 + V0_high " : "V0 ") +
                         units::format(o.V0 + o.V0_high, "L") + " does not exceed the swept volume piston_area x stroke " +
                         units::format(swept, "L") + ": the gas would be compressed to nothing inside the stroke and "
                         "the strut would lock; allowed: " + (two ? "V0 + V0_high" : "V0") + " > " + units::format(swept, "L") +
                         " (or a shorter stroke or smaller piston_area)");
            }
            checkRimFlanges(m, i);
            checkBeadRegion(m, i);
            const fe::MooneyRivlinParams& rub = g.fe_tyre.rubber;
            if (!(rub.A + rub.B > 0)) {
                fail(at_.gears[i], nullptr,
                     "<tyre><fe><rubber> A + B = " + units::format(rub.A + rub.B, "MPa") +
                         " is not > 0; the rubber's shear modulus 2(A + B) must be positive");
            }
            if (o.orifice_area > o.hydraulic_area) {
                fail(at_.oleos[i], "orifice_area",
                     "orifice_area " + show("oleo", "orifice_area", o.orifice_area) + " is larger than hydraulic_area " +
                         show("oleo", "hydraulic_area", o.hydraulic_area) + "; the orifice is a hole in that area");
            }
        }
        const ReleaseElementParams& r = m.holdback.element;
        if (r.ultimate < r.yield) {
            fail(at_.release, "ultimate",
                 "ultimate " + show("release_element", "ultimate", r.ultimate) + " is less than yield " +
                     show("release_element", "yield", r.yield) + "; ultimate must be >= yield");
        }
        checkFePin(m);
        const CatapultSpec& c = m.catapult;
        if (c.track_length < c.power_stroke) {
            fail(at_.catapult, "track_length",
                 "track_length " + show("catapult", "track_length", c.track_length) + " is less than power_stroke " +
                     show("catapult", "power_stroke", c.power_stroke) + "; the track must hold the power stroke");
        }
        if (!(m.deck.bow_x > c.power_stroke)) {
            fail(at_.deck, "bow_x",
                 "bow_x " + show("deck", "bow_x", m.deck.bow_x) + " is not > the catapult power_stroke " +
                     show("catapult", "power_stroke", c.power_stroke) + "; the power stroke must end on the deck");
        }
        const SimulationSpec& s = m.simulation;
        if (s.output_interval > s.t_end) {
            fail(at_.simulation, "output_interval",
                 "output_interval " + show("simulation", "output_interval", s.output_interval) +
                     " is longer than t_end " + show("simulation", "t_end", s.t_end));
        }
        double parts = m.launch_bar.mass;
        for (const GearSpec& g : m.gears) parts += g.unsprung_mass + g.wheels * g.tyre.mass;
        if (!(m.aircraft.mass > parts)) {
            fail(at_.aircraft, "mass",
                 "mass " + show("aircraft", "mass", m.aircraft.mass) +
                     " is not larger than the gear unsprung masses, wheels and launch bar together (" +
                     show("aircraft", "mass", parts) + "), which it includes");
        }
    }

    const ModelDocument& doc_;
    Places at_;
};

}  // namespace

// --- Reading the model ------------------------------------------------------

ModelSpec readModel(const ModelDocument& document) { return ModelReader(document).read(); }

ModelSpec loadModel(const std::string& path, const std::vector<std::string>& overrides) {
    ModelDocument document = ModelDocument::load(path);
    applyOverrides(document, overrides);
    return readModel(document);
}

}  // namespace catapult
