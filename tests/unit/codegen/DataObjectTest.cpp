// The hand-written ELF object of a render executable's scene bytes
// (compiler/codegen/DataObject.h): linked by the system compiler driver into a
// program, its symbol must name exactly the bytes written, 16-byte aligned,
// whatever they hold (zeros, every byte value, a size not a multiple of 8).
#include "Shell.h"

#include "compiler/codegen/DataObject.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace fs = std::filesystem;

namespace {

using imagin::test::shell;

TEST(DataObject, MachinesOfTriples) {
  EXPECT_EQ(imagin::codegen::elfMachineOf("x86_64-pc-linux-gnu"), 62u);
  EXPECT_EQ(imagin::codegen::elfMachineOf("aarch64-unknown-linux-gnu"), 183u);
  EXPECT_EQ(imagin::codegen::elfMachineOf("riscv64-unknown-linux-gnu"), 0u);
}

TEST(DataObject, LinkedProgramSeesTheBytes) {
  const unsigned machine = imagin::codegen::elfMachineOf(
#if defined(__x86_64__)
      "x86_64-"
#elif defined(__aarch64__)
      "aarch64-"
#else
      "unknown-"
#endif
  );
  if (machine == 0) GTEST_SKIP() << "no ELF machine for this host";
  fs::path dir = fs::temp_directory_path() / ("imagin-data-object-" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::string bytes;
  for (int i = 0; i < 100003; ++i) bytes.push_back(char((i * 7 + i / 256) & 0xff));
  bytes[5] = '\0';
  std::string error;
  ASSERT_TRUE(imagin::codegen::writeDataObject((dir / "data.o").string(), "test_blob", bytes, machine, error))
      << error;
  uint64_t sum = 0;
  for (unsigned char c : bytes) sum = sum * 31 + c;
  {
    std::ofstream main(dir / "main.cpp");
    main << "#include <cstdio>\n#include <cstdint>\n"
            "extern \"C\" const unsigned char test_blob[];\n"
            "int main() {\n"
            "  uint64_t sum = 0;\n"
            "  for (int i = 0; i < "
         << bytes.size()
         << "; ++i) sum = sum * 31 + test_blob[i];\n"
            "  std::printf(\"%llu %d\\n\", (unsigned long long)sum, int(reinterpret_cast<uintptr_t>(test_blob) % 16));\n"
            "}\n";
  }
  std::string out;
  ASSERT_EQ(shell("c++ -o " + (dir / "prog").string() + " " + (dir / "main.cpp").string() + " " +
                      (dir / "data.o").string() + " 2>&1",
                  out),
            0)
      << out;
  ASSERT_EQ(shell((dir / "prog").string(), out), 0);
  EXPECT_EQ(out, std::to_string(sum) + " 0\n");
  fs::remove_all(dir);
}

// Streamed in pieces, the object is the same file as written from the whole
// bytes; a source that fails leaves no file and its own message.
TEST(DataObject, StreamedInPiecesIsTheSameFile) {
  fs::path dir = fs::temp_directory_path() / ("imagin-data-object-stream-" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::string bytes;
  for (int i = 0; i < 70001; ++i) bytes.push_back(char((i * 13 + i / 97) & 0xff));
  std::string error;
  ASSERT_TRUE(imagin::codegen::writeDataObject((dir / "whole.o").string(), "blob", bytes, 62, error)) << error;
  uint64_t size = 0;
  ASSERT_TRUE(imagin::codegen::writeDataObject(
      (dir / "pieces.o").string(), "blob", 62,
      [&](const imagin::codegen::DataSink &sink) {
        for (size_t at = 0; at < bytes.size(); at += 4099)
          if (!sink(std::string_view(bytes).substr(at, 4099))) return false;
        return true;
      },
      size, error))
      << error;
  EXPECT_EQ(size, bytes.size());
  auto read = [](const fs::path &p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string whole = read(dir / "whole.o");
  EXPECT_EQ(read(dir / "pieces.o"), whole);
  EXPECT_GT(whole.size(), bytes.size());
  EXPECT_EQ(whole.substr(64, bytes.size()), bytes);   // the data at 64, as the section header says

  error.clear();
  EXPECT_FALSE(imagin::codegen::writeDataObject(
      (dir / "failed.o").string(), "blob", 62,
      [&](const imagin::codegen::DataSink &sink) {
        sink("half");
        error = "the scene could not be written";
        return false;
      },
      size, error));
  EXPECT_EQ(error, "the scene could not be written");
  EXPECT_FALSE(fs::exists(dir / "failed.o"));
  fs::remove_all(dir);
}

} // namespace
