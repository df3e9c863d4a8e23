// Replays fuzz inputs (seeds and the crashes the fuzzer found) through the fuzz target with
// the normal compiler, so that they stay regression tests.   usage: replay FILE_OR_DIR...
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char* argv[])
{
  int replayed = 0;
  for (int a = 1; a < argc; ++a)
  {
    std::vector<std::filesystem::path> files;
    if (std::filesystem::is_directory(argv[a]))
    {
      for (const auto& e : std::filesystem::directory_iterator(argv[a]))
        files.push_back(e.path());
    }
    else
    {
      files.emplace_back(argv[a]);
    }
    for (const auto& f : files)
    {
      std::ifstream in(f, std::ios::binary);
      const std::vector<char> bytes(
        (std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
      ++replayed;
    }
  }
  std::printf("replayed %d inputs\n", replayed);
  return replayed > 0 ? 0 : 1;
}
