#include "vtkCADReader.h"

#include "CADShape.h"
#include "ModelBlocks.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkObjectFactory.h>

#include <filesystem>
#include <fstream>

vtkStandardNewMacro(vtkCADReader);

vtkCADReader::vtkCADReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkCADReader::~vtkCADReader()
{
  this->SetFileName(nullptr);
}

int vtkCADReader::CanReadFile(const char* fileName)
{
  if (!fileName || !lattice::cad::IsCADFileName(fileName))
    return 0;
  std::error_code ec;
  return std::filesystem::is_regular_file(fileName, ec) && std::ifstream(fileName).good() ? 1 : 0;
}

int vtkCADReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out)
{
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(out, 0);
  this->HealingFixes = 0;
  this->NumberOfFaces = this->NumberOfFacesLeftOut = 0;
  this->NumberOfEdges = this->NumberOfVertices = this->NumberOfWarnings = 0;
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName set.");
    return 0;
  }
  this->UpdateProgress(0.0);
  lattice::cad::LoadOptions options;
  options.Heal = this->Heal;
  options.HealWholeShape = this->HealWholeShape;
  lattice::cad::LoadedShape loaded;
  std::string error;
  if (!lattice::cad::LoadShape(this->FileName, options, loaded, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  this->HealingFixes = loaded.HealingFixes;
  this->UpdateProgress(0.4);

  lattice::Model model;
  lattice::Diagnostics diagnostics;
  const bool converted = lattice::cad::ShapeToModel(
    loaded, model, diagnostics, [this](double f) { this->UpdateProgress(0.4 + 0.5 * f); },
    this->DetailedWarnings ? lattice::cad::FactReport::Details : lattice::cad::FactReport::Summary);
  this->NumberOfWarnings = static_cast<int>(diagnostics.Warnings.size());
  for (const std::string& warning : diagnostics.Warnings)
    vtkWarningMacro(<< this->FileName << ": " << warning);
  if (!converted)
  {
    for (const std::string& e : diagnostics.Errors)
      vtkErrorMacro(<< e);
    return 0;
  }
  lattice::input::ModelToBlocks(model, output);
  this->NumberOfFaces = static_cast<int>(model.Faces.size());
  this->NumberOfEdges = static_cast<int>(model.Edges.size());
  this->NumberOfVertices = static_cast<int>(model.Vertices.size());
  this->NumberOfFacesLeftOut = static_cast<int>(loaded.Faces.size()) - this->NumberOfFaces;
  vtkDebugMacro(<< this->FileName << ": " << this->NumberOfFaces << " faces ("
                << this->NumberOfFacesLeftOut << " left out), " << this->NumberOfEdges << " edges, "
                << this->NumberOfVertices << " vertices, " << this->HealingFixes
                << " healing fixes, " << this->NumberOfWarnings << " warnings");
  this->UpdateProgress(1.0);
  return 1;
}

void vtkCADReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Heal: " << (this->Heal ? "on" : "off") << "\n";
  os << indent << "HealWholeShape: " << (this->HealWholeShape ? "on" : "off") << "\n";
  os << indent << "DetailedWarnings: " << (this->DetailedWarnings ? "on" : "off") << "\n";
  os << indent << "HealingFixes: " << this->HealingFixes << "\n";
  os << indent << "NumberOfFaces: " << this->NumberOfFaces << " (left out "
     << this->NumberOfFacesLeftOut << ")\n";
  os << indent << "NumberOfEdges: " << this->NumberOfEdges << "\n";
  os << indent << "NumberOfVertices: " << this->NumberOfVertices << "\n";
  os << indent << "NumberOfWarnings: " << this->NumberOfWarnings << "\n";
}
