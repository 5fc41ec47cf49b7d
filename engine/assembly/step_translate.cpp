// The STEP module (libblockplan-step.so, engine/module/module.hpp): STEP through OpenCASCADE's XCAF,
// the instance tree walked from the free shapes down, each leaf product's solids tessellated once
// and placed by the composed locations of the path to it.

#include <BRepBndLib.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <Interface_Check.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <Poly_Triangulation.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <StepBasic_Product.hxx>
#include <StepBasic_ProductDefinition.hxx>
#include <StepBasic_ProductDefinitionFormation.hxx>
#include <StepData_StepModel.hxx>
#include <StepData_UndefinedEntity.hxx>
#include <StepRepr_NextAssemblyUsageOccurrence.hxx>
#include <TColStd_SequenceOfAsciiString.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TDF_Label.hxx>
#include <TDF_LabelSequence.hxx>
#include <TDF_Tool.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <tuple>

#include "blockplan/error.hpp"
#include "module.hpp"
#include "step_module.hpp"

namespace blockplan {
namespace fs = std::filesystem;

namespace {

std::string name_of(const TDF_Label& label) {
  Handle(TDataStd_Name) attribute;
  if (!label.FindAttribute(TDataStd_Name::GetID(), attribute)) return {};
  return TCollection_AsciiString(attribute->Get()).ToCString();  // UTF-8
}

std::string entry_of(const TDF_Label& label) {
  TCollection_AsciiString entry;
  TDF_Tool::Entry(label, entry);
  return entry.ToCString();
}

const char* shape_type_name(TopAbs_ShapeEnum type) {
  switch (type) {
    case TopAbs_COMPOUND:
      return "COMPOUND";
    case TopAbs_COMPSOLID:
      return "COMPSOLID";
    case TopAbs_SOLID:
      return "SOLID";
    case TopAbs_SHELL:
      return "SHELL";
    case TopAbs_FACE:
      return "FACE";
    case TopAbs_WIRE:
      return "WIRE";
    case TopAbs_EDGE:
      return "EDGE";
    case TopAbs_VERTEX:
      return "VERTEX";
    default:
      return "SHAPE";
  }
}

Eigen::Affine3d affine_of(const gp_Trsf& t) {
  Eigen::Affine3d a = Eigen::Affine3d::Identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) a.matrix()(i, j) = t.Value(i + 1, j + 1);
  return a;
}

/// The solid's faces as one triangle list in the frame of the shape it was found in, outward as
/// the B-rep orients its faces. Vertices on shared edges appear once per face; the assembly's
/// validation welds them (BRepMesh discretises each edge once, so they coincide).
TriMesh triangles_of(const TopoDS_Shape& solid, std::size_t& faces_without_mesh) {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3i> faces;
  for (TopExp_Explorer it(solid, TopAbs_FACE); it.More(); it.Next()) {
    const TopoDS_Face& face = TopoDS::Face(it.Current());
    TopLoc_Location location;
    const Handle(Poly_Triangulation) mesh = BRep_Tool::Triangulation(face, location);
    if (mesh.IsNull() || mesh->NbTriangles() == 0) {
      ++faces_without_mesh;
      continue;
    }
    const gp_Trsf to_shape = location.Transformation();
    const int first = static_cast<int>(points.size());
    for (int n = 1; n <= mesh->NbNodes(); ++n) {
      const gp_Pnt p = mesh->Node(n).Transformed(to_shape);
      points.emplace_back(p.X(), p.Y(), p.Z());
    }
    const bool reversed = face.Orientation() == TopAbs_REVERSED;
    for (int t = 1; t <= mesh->NbTriangles(); ++t) {
      int a = 0, b = 0, c = 0;
      mesh->Triangle(t).Get(a, b, c);
      if (reversed) std::swap(b, c);
      faces.emplace_back(first + a - 1, first + b - 1, first + c - 1);
    }
  }
  TriMesh out;
  out.vertices.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i)
    out.vertices.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
  out.triangles.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t i = 0; i < faces.size(); ++i) out.triangles.row(static_cast<Eigen::Index>(i)) = faces[i].transpose();
  return out;
}

class TreeWalk {
 public:
  TreeWalk(const StepReadOptions& options, StepModel& model) : options_(options), model_(model) {}

  /// `product` is a shape label (an assembly or a simple shape, never a reference), placed by
  /// `placed`; `node` is its tree node.
  void visit(const TDF_Label& product, const TopLoc_Location& placed, int node) {
    const std::string entry = entry_of(product);
    BP_CHECK(!on_path_.count(entry), input,
             "the instance tree has a cycle: product '" << name_of(product) << "' contains itself");
    on_path_.insert(entry);
    if (XCAFDoc_ShapeTool::IsAssembly(product)) {
      TDF_LabelSequence components;
      XCAFDoc_ShapeTool::GetComponents(product, components, false);
      std::map<std::string, int> seen;  // instances per product under this parent, for ordinals
      for (int k = 1; k <= components.Length(); ++k) {
        const TDF_Label& component = components.Value(k);
        TDF_Label referred;
        if (!XCAFDoc_ShapeTool::GetReferredShape(component, referred)) continue;
        StepNode child;
        child.product = name_of(referred);
        // a part whose shape representation holds several items (a solid beside construction
        // geometry) reads as an assembly of them, each named by OpenCASCADE after its type
        const std::string type = shape_type_name(XCAFDoc_ShapeTool::GetShape(referred).ShapeType());
        child.representation_item = !XCAFDoc_ShapeTool::IsAssembly(referred) && child.product == type;
        if (child.product.empty()) child.product = "part";
        const std::string stem = child.representation_item ? lower(type) : child.product;
        child.name = stem + "_" + std::to_string(++seen[stem]);
        child.parent = node;
        const int index = add_node(std::move(child));
        visit(referred, placed * XCAFDoc_ShapeTool::GetLocation(component), index);
      }
    } else {
      place_solids(product, placed, node);
    }
    on_path_.erase(entry);
  }

 private:
  static std::string lower(std::string text) {
    for (auto& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
  }

  int add_node(StepNode node) {
    model_.tree.push_back(std::move(node));
    return static_cast<int>(model_.tree.size()) - 1;
  }

  /// The solids of a simple shape, tessellated the first time its product is met.
  const std::vector<std::size_t>& shapes_of(const TDF_Label& product) {
    const std::string entry = entry_of(product);
    auto found = shapes_.find(entry);
    if (found != shapes_.end()) return found->second;
    std::vector<std::size_t>& indices = shapes_[entry];
    const TopoDS_Shape shape = XCAFDoc_ShapeTool::GetShape(product);
    std::vector<TopoDS_Shape> solids;
    for (TopExp_Explorer it(shape, TopAbs_SOLID); it.More(); it.Next()) solids.push_back(it.Current());
    if (solids.empty()) return indices;
    Bnd_Box box;
    BRepBndLib::Add(shape, box);
    const double diagonal = box.IsVoid() ? 0.0 : std::sqrt(box.SquareExtent());
    const double deflection = options_.deflection > 0 ? options_.deflection : options_.relative_deflection * diagonal;
    const std::string named = name_of(product), product_name = named.empty() ? "part" : named;
    BP_CHECK(deflection > 0, input, "product '" << named << "' has no extent to tessellate");
    BRepMesh_IncrementalMesh mesher(shape, deflection, false, options_.angular_deflection, true);
    for (std::size_t s = 0; s < solids.size(); ++s) {
      std::size_t faces_without_mesh = 0;
      model_.shapes.push_back(triangles_of(solids[s], faces_without_mesh));
      model_.shape_names.push_back(solids.size() == 1 ? product_name
                                                      : product_name + "_solid_" + std::to_string(s + 1));
      BP_CHECK(faces_without_mesh == 0, input,
               "product '" << product_name << "': " << faces_without_mesh
                           << " face(s) could not be tessellated (a broken B-rep face)");
      indices.push_back(model_.shapes.size() - 1);
    }
    return indices;
  }

  void place_solids(const TDF_Label& product, const TopLoc_Location& placed, int node) {
    const std::vector<std::size_t> shapes = shapes_of(product);
    if (shapes.empty()) {
      model_.tree[static_cast<std::size_t>(node)].skipped =
          std::string("a ") + shape_type_name(XCAFDoc_ShapeTool::GetShape(product).ShapeType()) + " with no solid";
      return;
    }
    const gp_Trsf& trsf = placed.Transformation();
    const bool rigid = std::abs(trsf.ScaleFactor() - 1.0) < 1e-12 && !trsf.IsNegative();
    const Eigen::Affine3d to_assembly = affine_of(trsf);
    const std::string product_name =
        model_.tree[static_cast<std::size_t>(node)].product;  // a copy: add_node grows the tree
    for (std::size_t s = 0; s < shapes.size(); ++s) {
      int at = node;
      if (shapes.size() > 1) {
        StepNode solid;
        solid.name = "solid_" + std::to_string(s + 1);
        solid.product = product_name;
        solid.parent = node;
        solid.representation_item = true;
        at = add_node(std::move(solid));
      }
      StepPart part;
      part.shape = shapes[s];
      part.rigid = rigid;
      const TriMesh& local = model_.shapes[shapes[s]];
      part.mesh = local;
      part.mesh.vertices =
          (local.vertices * to_assembly.linear().transpose()).rowwise() + to_assembly.translation().transpose();
      if (trsf.IsNegative()) part.mesh.triangles.col(1).swap(part.mesh.triangles.col(2));
      if (rigid) part.placement = Eigen::Isometry3d(to_assembly.matrix());
      model_.tree[static_cast<std::size_t>(at)].part = static_cast<int>(model_.parts.size());
      model_.parts.push_back(std::move(part));
    }
  }

  const StepReadOptions& options_;
  StepModel& model_;
  std::map<std::string, std::vector<std::size_t>> shapes_;  // by product label entry
  std::set<std::string> on_path_;
};

std::string product_name_of(const Handle(StepBasic_ProductDefinition) & definition) {
  if (definition.IsNull() || definition->Formation().IsNull() || definition->Formation()->OfProduct().IsNull() ||
      definition->Formation()->OfProduct()->Name().IsNull())
    return "?";
  return definition->Formation()->OfProduct()->Name()->ToCString();
}

/// OpenCASCADE refuses a product that contains itself only by failing the whole transfer; the
/// usage graph (NEXT_ASSEMBLY_USAGE_OCCURRENCE: assembly → component) says which product it is.
void check_usage_cycles(const Handle(StepData_StepModel) & file) {
  std::map<int, std::vector<int>> components;
  std::map<int, Handle(StepBasic_ProductDefinition)> definitions;
  for (int i = 1; i <= file->NbEntities(); ++i) {
    const auto usage = Handle(StepRepr_NextAssemblyUsageOccurrence)::DownCast(file->Value(i));
    if (usage.IsNull()) continue;
    const auto assembly = usage->RelatingProductDefinition(), component = usage->RelatedProductDefinition();
    if (assembly.IsNull() || component.IsNull()) continue;
    const int a = file->Number(assembly), c = file->Number(component);
    components[a].push_back(c);
    definitions[a] = assembly;
    definitions[c] = component;
  }
  std::map<int, int> state;  // 1: on the current path, 2: done
  std::vector<std::pair<int, std::size_t>> stack;
  for (const auto& start : components) {
    if (state[start.first]) continue;
    stack.assign(1, {start.first, 0});
    state[start.first] = 1;
    while (!stack.empty()) {
      auto& [node, next] = stack.back();
      const auto& out = components[node];
      if (next == out.size()) {
        state[node] = 2;
        stack.pop_back();
        continue;
      }
      const int child = out[next++];
      BP_CHECK(state[child] != 1, input,
               "the instance tree has a cycle: product '"
                   << product_name_of(definitions[child])
                   << "' contains itself (through its NEXT_ASSEMBLY_USAGE_OCCURRENCEs)");
      if (state[child] == 0) {
        state[child] = 1;
        stack.push_back({child, 0});
      }
    }
  }
}

/// The entities OpenCASCADE parsed but could not make sense of (an unknown type, or one that refers
/// to such an entity), with the first few of its complaints: what the transfer will leave out.
std::pair<std::size_t, std::string> unreadable_entities(const Handle(StepData_StepModel) & file) {
  std::size_t count = 0;
  std::string list;
  for (int i = 1; i <= file->NbEntities(); ++i) {
    if (!file->IsUnknownEntity(i) && !file->IsErrorEntity(i)) continue;
    if (++count > 3) continue;
    std::string what;
    if (const auto undefined = Handle(StepData_UndefinedEntity)::DownCast(file->Value(i)); !undefined.IsNull())
      what = std::string("unknown type ") + undefined->StepType();
    const Handle(Interface_Check) check = file->Check(i, true);
    if (what.empty() && !check.IsNull() && check->NbFails() > 0) what = check->CFail(1);
    list += (list.empty() ? "" : "; ") + std::string(file->StringLabel(file->Value(i))->ToCString()) + ": " + what;
  }
  if (count > 3) list += "; " + std::to_string(count - 3) + " more";
  return {count, list};
}

std::string file_length_unit(STEPControl_Reader& reader) {
  TColStd_SequenceOfAsciiString lengths, angles, solid_angles;
  reader.FileUnits(lengths, angles, solid_angles);
  return lengths.IsEmpty() ? std::string() : std::string(lengths.First().ToCString());
}

/// OpenCASCADE reports through a global messenger that prints to stdout; blockplan's output is its
/// own, so the printers go (once, and before any reader runs).
void silence_messenger() {
  static std::once_flag once;
  std::call_once(once, [] { Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream)); });
}

/// The product's tree and solids, read and tessellated by OpenCASCADE (read_step's checks and naming
/// done by the caller).
StepModel translate(const fs::path& path, const StepReadOptions& options) {
  silence_messenger();
  StepModel model;
  try {
    Handle(TDocStd_Document) document;
    XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", document);
    XCAFDoc_DocumentTool::SetLengthUnit(document, 0.001);  // the reader scales every length to mm
    STEPCAFControl_Reader reader;
    reader.SetNameMode(true);
    reader.SetColorMode(false);
    reader.SetLayerMode(false);
    reader.SetPropsMode(false);
    BP_CHECK(
        reader.ReadFile(path.string().c_str()) == IFSelect_RetDone, input,
        "unreadable STEP file: OpenCASCADE could not parse it (a syntax error, a truncated file or an unknown schema)");
    model.file_units = file_length_unit(reader.ChangeReader());
    check_usage_cycles(reader.ChangeReader().StepModel());
    std::tie(model.unreadable_entities, model.unreadable) = unreadable_entities(reader.ChangeReader().StepModel());
    BP_CHECK(reader.Transfer(document), input,
             "STEP file: OpenCASCADE could not transfer its shapes (no product it can translate)");
    const Handle(XCAFDoc_ShapeTool) tool = XCAFDoc_DocumentTool::ShapeTool(document->Main());
    TDF_LabelSequence roots;
    tool->GetFreeShapes(roots);
    TreeWalk walk(options, model);
    for (int k = 1; k <= roots.Length(); ++k) {
      StepNode root;
      root.product = name_of(roots.Value(k));
      if (root.product.empty()) root.product = path.stem().string();
      root.name = root.product;
      model.tree.push_back(root);
      walk.visit(roots.Value(k), TopLoc_Location(), static_cast<int>(model.tree.size()) - 1);
    }
    XCAFApp_Application::GetApplication()->Close(document);
  } catch (const Standard_Failure& failure) {
    BP_FAIL(input, "STEP file: OpenCASCADE failed reading it: " << failure.GetMessageString());
  }
  return model;
}

const detail::StepModule table{[](const fs::path& path, const StepReadOptions& options, StepModel& model) {
  return detail::guarded([&] { model = translate(path, options); });
}};

}  // namespace

}  // namespace blockplan

BLOCKPLAN_MODULE(step, blockplan::table)
