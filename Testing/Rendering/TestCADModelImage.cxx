// Meshes the CAD model Data/box-with-hole.vtm (the model format, read without OCCT; made by
// Data/make_cad_sample.sh) and compares its rendering with the baseline. Checks first that
// every face was meshed and that the cell array FaceId covers every face. The faces are
// coloured by FaceId, the triangles outlined, back faces culled (a face meshed inside out
// leaves a hole in the picture); the camera and the lights are fixed, not fitted to the mesh.
#include "vtkTrimmedSurfaceTriangulator.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkLight.h"
#include "vtkLookupTable.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTesting.h"
#include "vtkXMLMultiBlockDataReader.h"

#include <iostream>
#include <set>
#include <string>

namespace
{
// The block of `blocks` named `name`, or nullptr.
vtkDataObject* Block(vtkMultiBlockDataSet* blocks, const std::string& name)
{
  for (unsigned int i = 0; blocks && i < blocks->GetNumberOfBlocks(); ++i)
  {
    if (blocks->HasMetaData(i) &&
      name == blocks->GetMetaData(i)->Get(vtkMultiBlockDataSet::NAME()))
    {
      return blocks->GetBlock(i);
    }
  }
  return nullptr;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: TestCADModelImage MODEL.vtm -V baseline.png -T tmpdir\n";
    return 1;
  }
  vtkNew<vtkXMLMultiBlockDataReader> reader;
  reader->SetFileName(argv[1]);
  reader->Update();
  auto* faces = vtkMultiBlockDataSet::SafeDownCast(
    Block(vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0)), "Faces"));
  if (!faces || faces->GetNumberOfBlocks() == 0)
  {
    std::cerr << argv[1] << ": not a model (no Faces block)\n";
    return 1;
  }
  const int faceCount = static_cast<int>(faces->GetNumberOfBlocks());

  vtkNew<vtkTrimmedSurfaceTriangulator> triangulator;
  triangulator->SetInputConnection(reader->GetOutputPort());
  triangulator->SetRelativeTolerance(1e-3);
  triangulator->SetSharedPoints(false);
  triangulator->Update();
  vtkPolyData* mesh = triangulator->GetOutput();
  if (mesh->GetNumberOfPolys() == 0 || triangulator->GetNumberOfFaces() != faceCount ||
    triangulator->GetNumberOfFacesMeshed() != faceCount)
  {
    std::cerr << "model of " << faceCount << " faces: " << triangulator->GetNumberOfFaces()
              << " faces seen, " << triangulator->GetNumberOfFacesMeshed() << " meshed, "
              << mesh->GetNumberOfPolys() << " triangles\n";
    return 1;
  }
  vtkDataArray* faceId = mesh->GetCellData()->GetArray("FaceId");
  if (!faceId || faceId->GetNumberOfTuples() != mesh->GetNumberOfCells())
  {
    std::cerr << "no cell array FaceId of one value per triangle\n";
    return 1;
  }
  std::set<int> present;
  for (vtkIdType c = 0; c < faceId->GetNumberOfTuples(); ++c)
  {
    const double id = faceId->GetComponent(c, 0);
    if (id < 1 || id > faceCount || id != static_cast<int>(id))
    {
      std::cerr << "triangle " << c << ": FaceId " << id << " outside 1.." << faceCount << "\n";
      return 1;
    }
    present.insert(static_cast<int>(id));
  }
  if (static_cast<int>(present.size()) != faceCount)
  {
    std::cerr << "FaceId covers " << present.size() << " of the " << faceCount << " faces\n";
    return 1;
  }
  std::cout << faceCount << " faces, " << mesh->GetNumberOfPolys() << " triangles, tolerance "
            << triangulator->GetToleranceUsed() << "\n";

  // One fixed colour per face (not a colour map fitted to the data).
  static const double palette[][3] = { { 0.85, 0.62, 0.32 }, { 0.40, 0.62, 0.85 },
    { 0.55, 0.78, 0.45 }, { 0.88, 0.45, 0.45 }, { 0.70, 0.55, 0.85 }, { 0.90, 0.82, 0.40 },
    { 0.45, 0.80, 0.78 }, { 0.80, 0.80, 0.80 } };
  const int paletteSize = static_cast<int>(sizeof(palette) / sizeof(palette[0]));
  vtkNew<vtkLookupTable> colours;
  colours->SetNumberOfTableValues(faceCount);
  colours->SetTableRange(1, faceCount);
  for (int k = 0; k < faceCount; ++k)
  {
    const double* rgb = palette[k % paletteSize];
    colours->SetTableValue(k, rgb[0], rgb[1], rgb[2], 1.0);
  }
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(triangulator->GetOutputPort());
  mapper->SetScalarModeToUseCellFieldData();
  mapper->SelectColorArray("FaceId");
  mapper->SetLookupTable(colours);
  mapper->UseLookupTableScalarRangeOn();
  mapper->ScalarVisibilityOn();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetAmbient(0.25);
  actor->GetProperty()->SetDiffuse(0.75);
  actor->GetProperty()->SetSpecular(0.0);
  actor->GetProperty()->EdgeVisibilityOn();
  actor->GetProperty()->SetEdgeColor(0.2, 0.15, 0.1);
  actor->GetProperty()->BackfaceCullingOn();

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(1, 1, 1);
  // The box spans (-2, -2, 0) .. (2, 2, 2), the hole runs along z through the origin.
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.8);
  camera->SetPosition(5.5, -8.0, 7.5);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(30.0);
  camera->SetClippingRange(1.0, 40.0);
  renderer->AutomaticLightCreationOff();
  vtkNew<vtkLight> key;
  key->SetLightTypeToSceneLight();
  key->SetPosition(9.0, -7.0, 11.0);
  key->SetFocalPoint(0.0, 0.0, 0.0);
  key->SetIntensity(0.85);
  renderer->AddLight(key);
  vtkNew<vtkLight> fill;
  fill->SetLightTypeToSceneLight();
  fill->SetPosition(-8.0, -9.0, 3.0);
  fill->SetFocalPoint(0.0, 0.0, 0.0);
  fill->SetIntensity(0.35);
  renderer->AddLight(fill);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 300);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  window->Render();

  vtkNew<vtkTesting> testing;
  for (int i = 2; i < argc; ++i)
  {
    testing->AddArgument(argv[i]);
  }
  if (!testing->IsValidImageSpecified())
  {
    std::cerr << "no baseline given (-V): refusing to pass without comparing\n";
    return 1;
  }
  testing->SetRenderWindow(window);
  const int result = testing->RegressionTest(0.05);
  return result == vtkTesting::PASSED ? 0 : 1;
}
