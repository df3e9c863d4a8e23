// Reading CAD files with OCCT, healing what fails CADHeal.h's checks (CADShape.h: LoadShape,
// IsCADFileName).
#include "CADShape.h"

#include "CADHeal.h"
#include "OcctSignals.h"
#include "OcctText.h"

#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESCAFControl_Reader.hxx>
#include <IGESControl_Reader.hxx>
#include <Interface_Static.hxx>
#include <Message_ListOfMsg.hxx>
#include <Quantity_Color.hxx>
#include <Resource_Manager.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <STEPControl_Reader.hxx>
#include <ShapeBuild_ReShape.hxx>
#include <ShapeExtend_DataMapOfShapeListOfMsg.hxx>
#include <ShapeExtend_DataMapOfTransientListOfMsg.hxx>
#include <ShapeExtend_MsgRegistrator.hxx>
#include <ShapeFix_Shape.hxx>
#include <ShapeProcess_Context.hxx>
#include <Standard_ErrorHandler.hxx>
#include <Standard_Failure.hxx>
#include <TCollection_AsciiString.hxx>
#include <TDF_Label.hxx>
#include <TDF_LabelSequence.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_ColorTool.hxx>
#include <XCAFDoc_ColorType.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <type_traits>

namespace lattice
{
namespace cad
{
namespace
{

std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

enum class FileFormat
{
  Unknown,
  Step,
  Iges,
  Brep
};

FileFormat FormatOf(const std::string& path)
{
  const std::string ext = Lower(std::filesystem::path(path).extension().string());
  if (ext == ".step" || ext == ".stp")
    return FileFormat::Step;
  if (ext == ".iges" || ext == ".igs")
    return FileFormat::Iges;
  if (ext == ".brep" || ext == ".brp")
    return FileFormat::Brep;
  return FileFormat::Unknown;
}

// ---- XCAF: parts, names and colours ----------------------------------------------------

struct Attributed
{
  TopoDS_Shape Shape; // located as in the document's free shapes
  int PartId = 0;
  std::string Name;
  bool HasColor = false;
  std::array<double, 3> Color{ { 0.0, 0.0, 0.0 } };
};

std::string LabelName(const TDF_Label& label)
{
  Handle(TDataStd_Name) name;
  if (!label.FindAttribute(TDataStd_Name::GetID(), name))
    return std::string();
  return TCollection_AsciiString(name->Get()).ToCString();
}

class XcafWalker
{
public:
  XcafWalker(const Handle(TDocStd_Document) & doc)
    : Shapes(XCAFDoc_DocumentTool::ShapeTool(doc->Main()))
    , Colors(XCAFDoc_DocumentTool::ColorTool(doc->Main()))
  {
  }

  /// The free shapes: one shape, or a compound of them.
  TopoDS_Shape Walk()
  {
    TDF_LabelSequence roots;
    this->Shapes->GetFreeShapes(roots);
    TopoDS_Compound compound;
    BRep_Builder builder;
    builder.MakeCompound(compound);
    TopoDS_Shape single;
    for (Standard_Integer i = 1; i <= roots.Length(); ++i)
    {
      const TopoDS_Shape shape = XCAFDoc_ShapeTool::GetShape(roots.Value(i));
      if (shape.IsNull())
        continue;
      this->Visit(roots.Value(i), TopLoc_Location(), Attributed());
      builder.Add(compound, shape);
      single = (roots.Length() == 1) ? shape : TopoDS_Shape();
    }
    return single.IsNull() ? TopoDS_Shape(compound) : single;
  }

  std::vector<Attributed> Parts;     // one per simple shape instance, PartId = index + 1
  std::vector<Attributed> SubShapes; // named or coloured sub-shapes of parts

private:
  bool Color(const TDF_Label& label, std::array<double, 3>& rgb) const
  {
    Quantity_Color color;
    if (!this->Colors->GetColor(label, XCAFDoc_ColorSurf, color) &&
      !this->Colors->GetColor(label, XCAFDoc_ColorGen, color))
      return false;
    color.Values(rgb[0], rgb[1], rgb[2], Quantity_TOC_sRGB);
    return true;
  }

  void Visit(const TDF_Label& label, const TopLoc_Location& location, Attributed inherited)
  {
    std::array<double, 3> rgb;
    if (this->Color(label, rgb))
    {
      inherited.HasColor = true;
      inherited.Color = rgb;
    }
    if (XCAFDoc_ShapeTool::IsAssembly(label))
    {
      TDF_LabelSequence components;
      XCAFDoc_ShapeTool::GetComponents(label, components);
      for (Standard_Integer i = 1; i <= components.Length(); ++i)
      {
        const TDF_Label& component = components.Value(i);
        TDF_Label referred;
        if (!XCAFDoc_ShapeTool::GetReferredShape(component, referred))
          continue;
        Attributed instance = inherited;
        if (this->Color(component, rgb))
        {
          instance.HasColor = true;
          instance.Color = rgb;
        }
        this->Visit(referred, location * XCAFDoc_ShapeTool::GetLocation(component), instance);
      }
      return;
    }
    const TopoDS_Shape shape = XCAFDoc_ShapeTool::GetShape(label);
    if (shape.IsNull())
      return;
    Attributed part = inherited;
    part.Shape = shape.Moved(location);
    part.PartId = static_cast<int>(this->Parts.size()) + 1;
    part.Name = LabelName(label);
    this->Parts.push_back(part);

    TDF_LabelSequence subs;
    XCAFDoc_ShapeTool::GetSubShapes(label, subs);
    for (Standard_Integer i = 1; i <= subs.Length(); ++i)
    {
      Attributed sub;
      sub.PartId = part.PartId;
      sub.Name = LabelName(subs.Value(i));
      sub.HasColor = this->Color(subs.Value(i), sub.Color);
      const TopoDS_Shape subShape = XCAFDoc_ShapeTool::GetShape(subs.Value(i));
      if (subShape.IsNull() || (sub.Name.empty() && !sub.HasColor))
        continue;
      sub.Shape = subShape.Moved(location);
      this->SubShapes.push_back(sub);
    }
  }

  Handle(XCAFDoc_ShapeTool) Shapes;
  Handle(XCAFDoc_ColorTool) Colors;
};

// While alive, the STEP or IGES translator does not heal the whole shape inside its transfer
// (its default: ShapeFix_Shape over every face, most of the reading time), so that only what
// fails CADHeal's checks is healed (HealFaults). The translator looks its sequence up in the
// resource manager of its resource name, which OCCT shares process-wide: an empty sequence
// there, named in the translator's sequence parameter, restored afterwards.
class TranslatorHealingOff
{
public:
  explicit TranslatorHealingOff(FileFormat format)
    : Parameter(format == FileFormat::Step ? "read.step.sequence" : "read.iges.sequence")
  {
    const char* resources = Interface_Static::CVal(
      format == FileFormat::Step ? "read.step.resource.name" : "read.iges.resource.name");
    const char* old = Interface_Static::CVal(this->Parameter);
    if (!resources || !old)
      return;
    this->Old = old;
    Handle(ShapeProcess_Context) context = new ShapeProcess_Context(resources);
    if (context->ResourceManager().IsNull())
      return;
    context->ResourceManager()->SetResource("LatticeNoHealing.exec.op", "");
    this->Set = Interface_Static::SetCVal(this->Parameter, "LatticeNoHealing");
  }
  ~TranslatorHealingOff()
  {
    if (this->Set)
      Interface_Static::SetCVal(this->Parameter, this->Old.c_str());
  }
  TranslatorHealingOff(const TranslatorHealingOff&) = delete;
  TranslatorHealingOff& operator=(const TranslatorHealingOff&) = delete;

private:
  const char* Parameter;
  std::string Old;
  bool Set = false;
};

// Reads through an XCAF document; false (shape null) when the file reads but does not
// transfer, error set when the file cannot be read at all.
template<typename CafReader>
bool ReadXcaf(const std::string& path, TopoDS_Shape& shape, std::vector<Attributed>& parts,
  std::vector<Attributed>& subShapes, std::string& error)
{
  Handle(XCAFApp_Application) application = XCAFApp_Application::GetApplication();
  Handle(TDocStd_Document) doc;
  application->NewDocument("MDTV-XCAF", doc);
  bool ok = false;
  try
  {
    OCC_CATCH_SIGNALS
    CafReader reader;
    const TranslatorHealingOff off(
      std::is_same<CafReader, STEPCAFControl_Reader>::value ? FileFormat::Step : FileFormat::Iges);
    reader.SetColorMode(Standard_True);
    reader.SetNameMode(Standard_True);
    reader.SetLayerMode(Standard_False);
    if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
    {
      error = "cannot read " + path + " (not a valid file of its format)";
    }
    else if (reader.Transfer(doc))
    {
      XcafWalker walker(doc);
      shape = walker.Walk();
      parts = std::move(walker.Parts);
      subShapes = std::move(walker.SubShapes);
      ok = !shape.IsNull();
    }
  }
  catch (const Standard_Failure& failure)
  {
    error = "cannot read " + path + ": " + FailureText(failure);
    ok = false;
  }
  application->Close(doc);
  return ok;
}

template<typename Reader>
bool ReadPlain(const std::string& path, TopoDS_Shape& shape, std::string& error)
{
  Reader reader;
  const TranslatorHealingOff off(
    std::is_same<Reader, STEPControl_Reader>::value ? FileFormat::Step : FileFormat::Iges);
  if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
  {
    error = "cannot read " + path + " (not a valid file of its format)";
    return false;
  }
  reader.TransferRoots();
  shape = reader.OneShape();
  return !shape.IsNull();
}

int CountFaces(const TopoDS_Shape& shape)
{
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  return faces.Extent();
}

// Faces of `shape` (after healing: context->Apply(shape)) get the attributes of `from`.
void Assign(const Attributed& from, const TopoDS_Shape& shape,
  const TopTools_IndexedMapOfShape& faces, std::vector<FaceAttributes>& out, bool partLevel)
{
  for (TopExp_Explorer e(shape, TopAbs_FACE); e.More(); e.Next())
  {
    const int index = faces.FindIndex(e.Current());
    if (index <= 0)
      continue;
    FaceAttributes& a = out[static_cast<std::size_t>(index - 1)];
    if (partLevel)
      a.PartId = from.PartId;
    if (!from.Name.empty())
      a.Name = from.Name;
    if (from.HasColor)
    {
      a.HasColor = true;
      a.Color = from.Color;
    }
  }
}

// ShapeFix_Shape on the whole shape; HealingFixes counts the messages it recorded (at least 1
// when it reports any change).
TopoDS_Shape HealWholeShape(
  const TopoDS_Shape& shape, Handle(ShapeBuild_ReShape) & context, LoadedShape& out)
{
  Handle(ShapeFix_Shape) fixer = new ShapeFix_Shape(shape);
  Handle(ShapeExtend_MsgRegistrator) messages = new ShapeExtend_MsgRegistrator;
  fixer->SetMsgRegistrator(messages);
  fixer->Perform();
  int fixes = 0;
  for (ShapeExtend_DataMapOfShapeListOfMsg::Iterator it(messages->MapShape()); it.More(); it.Next())
    fixes += it.Value().Extent();
  for (ShapeExtend_DataMapOfTransientListOfMsg::Iterator it(messages->MapTransient()); it.More();
       it.Next())
    fixes += it.Value().Extent();
  if (fixes == 0 && fixer->Status(ShapeExtend_DONE))
    fixes = 1;
  out.HealingFixes = fixes;
  context = fixer->Context();
  return fixer->Shape();
}

// ShapeFix on the faces and shells that fail HealFaults' checks; HealingFixes counts those that
// pass them afterwards.
TopoDS_Shape HealOnlyFaults(
  const TopoDS_Shape& shape, Handle(ShapeBuild_ReShape) & context, LoadedShape& out)
{
  HealReport report;
  TopoDS_Shape healed = HealFaults(shape, context, report);
  out.HealingFixes = report.FacesHealed + report.ShellsHealed;
  const std::string summary = report.Summary();
  if (!summary.empty())
    out.Warnings.push_back(summary);
  return healed;
}

// LoadShape, with OCCT's signals already turned into exceptions.
bool ReadAndHeal(
  const std::string& path, const LoadOptions& options, LoadedShape& out, std::string& error)
{
  const auto start = std::chrono::steady_clock::now();
  out = LoadedShape();
  out.SourceFile = path;
  error.clear();
  const FileFormat format = FormatOf(path);
  if (format == FileFormat::Unknown)
  {
    error =
      "cannot read " + path + ": unknown extension (expected .step, .stp, .iges, .igs or .brep)";
    return false;
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec) || !std::ifstream(path).good())
  {
    error = "cannot open " + path + ": no such readable file";
    return false;
  }

  TopoDS_Shape shape;
  std::vector<Attributed> parts;
  std::vector<Attributed> subShapes;
  try
  {
    OCC_CATCH_SIGNALS
    switch (format)
    {
      case FileFormat::Step:
      case FileFormat::Iges:
        out.Format = format == FileFormat::Step ? "STEP" : "IGES";
        if (options.UseXCAF)
        {
          const bool ok = format == FileFormat::Step
            ? ReadXcaf<STEPCAFControl_Reader>(path, shape, parts, subShapes, error)
            : ReadXcaf<IGESCAFControl_Reader>(path, shape, parts, subShapes, error);
          if (!error.empty())
            return false;
          // No second reading when the first gave nothing: a translator that failed on a
          // broken file can leave OCCT's reader state such that reading again never ends.
          if (!ok || CountFaces(shape) == 0)
          {
            error = "cannot read " + path + ": the file holds no faces that translate";
            return false;
          }
          out.FromXCAF = true;
        }
        else
        {
          const bool ok = format == FileFormat::Step
            ? ReadPlain<STEPControl_Reader>(path, shape, error)
            : ReadPlain<IGESControl_Reader>(path, shape, error);
          if (!error.empty())
            return false;
          if (!ok)
            shape.Nullify();
        }
        break;
      case FileFormat::Brep:
      {
        out.Format = "BREP";
        BRep_Builder builder;
        if (!BRepTools::Read(shape, path.c_str(), builder))
        {
          error = "cannot read " + path + " (not a valid BREP file)";
          return false;
        }
        break;
      }
      case FileFormat::Unknown:
        break;
    }
  }
  catch (const Standard_Failure& failure)
  {
    error = "cannot read " + path + ": " + FailureText(failure);
    return false;
  }
  if (shape.IsNull() || CountFaces(shape) == 0)
  {
    error = "cannot read " + path + ": the file holds no faces";
    return false;
  }

  Handle(ShapeBuild_ReShape) context;
  if (options.Heal)
  {
    try
    {
      OCC_CATCH_SIGNALS
      TopoDS_Shape healed = options.HealWholeShape ? HealWholeShape(shape, context, out)
                                                   : HealOnlyFaults(shape, context, out);
      if (healed.IsNull() || CountFaces(healed) == 0)
      {
        out.Warnings.push_back("shape healing gave an empty shape; the shape is used as read");
        out.HealingFixes = 0;
        context.Nullify();
      }
      else
        shape = healed;
    }
    catch (const Standard_Failure& failure)
    {
      out.Warnings.push_back(
        "shape healing failed (" + FailureText(failure) + "); the shape is used as read");
      out.HealingFixes = 0;
      context.Nullify();
    }
  }
  out.Shape = shape;

  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  out.Faces.assign(static_cast<std::size_t>(faces.Extent()), FaceAttributes());
  if (out.FromXCAF)
  {
    out.NumberOfParts = static_cast<int>(parts.size());
    auto healedOf = [&](const TopoDS_Shape& s) { return context.IsNull() ? s : context->Apply(s); };
    for (const Attributed& part : parts)
      Assign(part, healedOf(part.Shape), faces, out.Faces, true);
    // Larger sub-shapes (solids, shells) first, so that a face's own name and colour win.
    std::stable_sort(subShapes.begin(), subShapes.end(),
      [](const Attributed& a, const Attributed& b)
      { return a.Shape.ShapeType() < b.Shape.ShapeType(); });
    for (const Attributed& sub : subShapes)
      Assign(sub, healedOf(sub.Shape), faces, out.Faces, false);
    int orphans = 0;
    for (const FaceAttributes& a : out.Faces)
      orphans += a.PartId == 0 ? 1 : 0;
    if (orphans > 0)
      out.Warnings.push_back(std::to_string(orphans) + " faces belong to no XCAF part (PartId 0)");
  }
  else
  {
    out.NumberOfParts = 1;
    for (FaceAttributes& a : out.Faces)
      a.PartId = 1;
  }
  out.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}

} // namespace

bool IsCADFileName(const std::string& path)
{
  return FormatOf(path) != FileFormat::Unknown;
}

bool LoadShape(
  const std::string& path, const LoadOptions& options, LoadedShape& out, std::string& error)
{
  const OcctSignalScope signals;
  try
  {
    OCC_CATCH_SIGNALS
    return ReadAndHeal(path, options, out, error);
  }
  catch (const Standard_Failure& failure)
  {
    out = LoadedShape();
    error = "cannot read " + path + ": " + FailureText(failure);
    return false;
  }
}

} // namespace cad
} // namespace lattice
