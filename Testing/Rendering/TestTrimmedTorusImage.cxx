// Renders the torus trimmed by Data/disk-with-holes.vtp and compares it with the baseline.
#include "vtkTrimmedSurfaceTriangulator.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkParametricTorus.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTesting.h"
#include "vtkXMLPolyDataReader.h"

#include <iostream>

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: TestTrimmedTorusImage TRIMS.vtp -V baseline.png -T tmpdir\n";
    return 1;
  }
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(argv[1]);
  vtkNew<vtkParametricTorus> torus;
  vtkNew<vtkTrimmedSurfaceTriangulator> triangulator;
  triangulator->SetParametricFunction(torus);
  triangulator->SetInputConnection(reader->GetOutputPort());
  triangulator->SetTrimCoordinatesToNormalized();
  triangulator->SetResolution(48, 32);
  triangulator->Update();
  if (triangulator->GetOutput()->GetNumberOfCells() == 0)
  {
    std::cerr << "empty mesh\n";
    return 1;
  }

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(triangulator->GetOutputPort());
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.85, 0.62, 0.32);
  actor->GetProperty()->EdgeVisibilityOn();
  actor->GetProperty()->SetEdgeColor(0.25, 0.15, 0.1);
  vtkNew<vtkProperty> back;
  back->SetColor(0.4, 0.55, 0.8);
  actor->SetBackfaceProperty(back);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(1, 1, 1);
  renderer->GetActiveCamera()->Elevation(40);
  renderer->GetActiveCamera()->Azimuth(25);
  renderer->ResetCamera();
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
