// vtkCADReader (LatticeTriangulation::IOCAD): the model multiblock of docs/model-format.md
// from a generated .brep and a corpus STEP file, read back by ModelFromBlocks; bad files are
// errors with an empty output, no crash.
#include "ModelBlocks.h"
#include "vtkCADReader.h"

#include <vtkCommand.h>
#include <vtkDataObject.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace
{

class Messages : public vtkCommand
{
public:
  static Messages* New() { return new Messages; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    const std::string text = data ? static_cast<const char*>(data) : "";
    if (event == vtkCommand::ErrorEvent)
      this->Errors += text;
    else
      this->Warnings += text;
  }
  std::string Errors, Warnings;
};

vtkMultiBlockDataSet* Child(vtkMultiBlockDataSet* m, const char* name)
{
  for (unsigned int i = 0; i < m->GetNumberOfBlocks(); ++i)
    if (m->HasMetaData(i) && m->GetMetaData(i)->Get(vtkCompositeDataSet::NAME()) &&
      std::string(m->GetMetaData(i)->Get(vtkCompositeDataSet::NAME())) == name)
      return vtkMultiBlockDataSet::SafeDownCast(m->GetBlock(i));
  return nullptr;
}

} // namespace

TEST(CADReader, ReadsAGeneratedBox)
{
  const std::string path = std::string(LT_CAD_GENERATED_DIR) + "/box-with-hole.brep";
  EXPECT_EQ(vtkCADReader::CanReadFile(path.c_str()), 1);
  vtkNew<vtkCADReader> reader;
  EXPECT_TRUE(reader->GetHeal());
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkMultiBlockDataSet* out = reader->GetOutput();
  ASSERT_NE(out, nullptr);
  EXPECT_TRUE(lattice::input::IsModel(out));
  vtkMultiBlockDataSet* faces = Child(out, "Faces");
  ASSERT_NE(faces, nullptr);
  EXPECT_EQ(faces->GetNumberOfBlocks(), 7u);
  EXPECT_EQ(reader->GetNumberOfFaces(), 7);
  EXPECT_EQ(reader->GetNumberOfEdges(), 15);
  EXPECT_EQ(reader->GetNumberOfVertices(), 10);
  EXPECT_EQ(reader->GetNumberOfFacesLeftOut(), 0);
  EXPECT_GE(reader->GetHealingFixes(), 0);

  lattice::Model model;
  std::string error;
  ASSERT_TRUE(lattice::input::ModelFromBlocks(out, model, error)) << error;
  EXPECT_EQ(model.Faces.size(), 7u);
  EXPECT_EQ(model.Edges.size(), 15u);
  EXPECT_EQ(model.SourceFile, path);
}

TEST(CADReader, ReadsACorpusModel)
{
  const fs::path path = fs::path(LT_CAD_CORPUS_DIR) / "as1-oc-214.stp";
  if (!fs::exists(path))
    GTEST_SKIP() << "no CAD corpus at " << LT_CAD_CORPUS_DIR;
  vtkNew<vtkCADReader> reader;
  reader->SetFileName(path.string().c_str());
  reader->Update();
  EXPECT_EQ(reader->GetNumberOfFaces(), 160);
  lattice::Model model;
  std::string error;
  ASSERT_TRUE(lattice::input::ModelFromBlocks(reader->GetOutput(), model, error)) << error;
  ASSERT_EQ(model.Faces.size(), 160u);
  int named = 0;
  for (const lattice::ModelFace& f : model.Faces)
    named += f.Name.empty() ? 0 : 1;
  EXPECT_GT(named, 0);
}

// The hole's circles of a box (their (u,v) curves on the two planar faces approximated by
// B-splines) are tolerance facts: one warning per kind by default, each one with
// DetailedWarnings.
TEST(CADReader, ToleranceFactsAreOneLinePerKindUnlessDetailed)
{
  const std::string path = std::string(LT_CAD_GENERATED_DIR) + "/box-with-hole.brep";
  vtkNew<vtkCADReader> reader;
  vtkNew<Messages> summary, details;
  reader->SetFileName(path.c_str());
  EXPECT_FALSE(reader->GetDetailedWarnings());
  const unsigned long tag = reader->AddObserver(vtkCommand::WarningEvent, summary);
  reader->Update();
  const int summaryLines = reader->GetNumberOfWarnings();
  reader->RemoveObserver(tag);
  reader->AddObserver(vtkCommand::WarningEvent, details);
  reader->DetailedWarningsOn();
  reader->Update();
  EXPECT_NE(summary->Warnings.find(", the worst: "), std::string::npos) << summary->Warnings;
  EXPECT_NE(summary->Warnings.find("(detailed warnings list each)"), std::string::npos);
  EXPECT_GT(reader->GetNumberOfWarnings(), summaryLines) << details->Warnings;
  for (const char* each : { ": edge ", ": face " })
    EXPECT_EQ(summary->Warnings.find(path + each), std::string::npos)
      << "a line per fact without DetailedWarnings: " << summary->Warnings;
  EXPECT_NE(details->Warnings.find(path + ": face "), std::string::npos) << details->Warnings;
}

TEST(CADReader, BadFilesAreErrors)
{
  const fs::path dir = fs::temp_directory_path() / ("lt-cad-reader-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path garbage = dir / "garbage.step";
  {
    std::ofstream out(garbage, std::ios::binary);
    for (int i = 0; i < 1000; ++i)
      out.put(static_cast<char>(i * 31 % 251));
  }
  for (const fs::path& p : { garbage, dir / "missing.igs", dir / "x.unknown" })
  {
    vtkNew<vtkCADReader> reader;
    vtkNew<Messages> messages;
    reader->AddObserver(vtkCommand::ErrorEvent, messages);
    reader->AddObserver(vtkCommand::WarningEvent, messages);
    reader->SetFileName(p.string().c_str());
    reader->Update();
    EXPECT_NE(messages->Errors.find(p.string()), std::string::npos)
      << p << ": error does not name the file: " << messages->Errors;
    EXPECT_EQ(reader->GetOutput()->GetNumberOfBlocks(), 0u) << p;
  }
  vtkNew<vtkCADReader> reader;
  vtkNew<Messages> messages;
  reader->AddObserver(vtkCommand::ErrorEvent, messages);
  reader->Update();
  EXPECT_NE(messages->Errors.find("FileName"), std::string::npos);
  EXPECT_EQ(vtkCADReader::CanReadFile((dir / "x.unknown").string().c_str()), 0);
  EXPECT_EQ(vtkCADReader::CanReadFile(nullptr), 0);
  fs::remove_all(dir);
}
