#include "compiler/codegen/ExecutableLinker.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#ifndef IMAGIN_RUNTIME_LIBS_BUILD
#define IMAGIN_RUNTIME_LIBS_BUILD ""
#endif
#ifndef IMAGIN_INSTALL_LIBDIR
#define IMAGIN_INSTALL_LIBDIR ""
#endif
#ifndef IMAGIN_SYSTEM_LIBS
#define IMAGIN_SYSTEM_LIBS ""
#endif

extern char **environ;

namespace fs = std::filesystem;

namespace imagin::codegen {
namespace {

// In link order: each library only needs the ones after it.
const char *const kRuntimeLibraryNames[] = {"imagin_exe_main", "imagin_video", "imagin_render",
                                            "imagin_scene", "imagin_math", "imagin_ir"};

std::vector<std::string> split(std::string_view list, char sep) {
  std::vector<std::string> parts;
  while (!list.empty()) {
    size_t p = list.find(sep);
    if (p) parts.emplace_back(list.substr(0, p));
    if (p == std::string_view::npos) break;
    list.remove_prefix(p + 1);
  }
  return parts;
}

bool allExist(const std::vector<std::string> &paths) {
  std::error_code ec;
  for (const auto &p : paths)
    if (!fs::exists(p, ec)) return false;
  return !paths.empty();
}

std::vector<std::string> inDirectory(const fs::path &dir) {
  std::vector<std::string> paths;
  for (const char *name : kRuntimeLibraryNames)
    paths.push_back((dir / ("lib" + std::string(name) + ".a")).string());
  return paths;
}

// Runs argv with stdout and stderr into `log`; returns the exit status.
int run(const std::vector<std::string> &args, const std::string &log) {
  std::vector<char *> argv;
  for (const auto &a : args) argv.push_back(const_cast<char *>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string readAll(const std::string &path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs a link command with its output into `log`; on failure `error` names
// `what`, the command and the linker's output.
bool runLinker(const std::vector<std::string> &args, const std::string &log, const char *what,
               std::string &error) {
  if (run(args, log) == 0) return true;
  std::string command;
  for (const auto &a : args) command += (command.empty() ? "" : " ") + a;
  error = std::string("linking ") + what + " failed (" + command + ")";
  std::string output = readAll(log);
  if (!output.empty()) error += ":\n" + output;
  return false;
}

} // namespace

std::vector<std::string> findRuntimeLibraries(std::string &error) {
  if (const char *dir = std::getenv("IMAGINC_RUNTIME_DIR")) {
    auto paths = inDirectory(dir);
    if (allExist(paths)) return paths;
  }
  auto built = split(IMAGIN_RUNTIME_LIBS_BUILD, '|');
  if (built.size() == std::size(kRuntimeLibraryNames) && allExist(built)) return built;
  // Installed: PREFIX/bin/imaginc next to PREFIX/lib/imaginc.
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    auto paths = inDirectory(self.parent_path().parent_path() / "lib" / "imaginc");
    if (allExist(paths)) return paths;
  }
  if (*IMAGIN_INSTALL_LIBDIR) {
    auto paths = inDirectory(IMAGIN_INSTALL_LIBDIR);
    if (allExist(paths)) return paths;
  }
  error = "cannot find the runtime libraries (libimagin_exe_main.a, …); set IMAGINC_RUNTIME_DIR";
  return {};
}

bool linkExecutable(const std::vector<std::string> &objects, const std::string &outputPath, std::string &error) {
  std::vector<std::string> libs = findRuntimeLibraries(error);
  if (libs.empty()) return false;
  const char *cxx = std::getenv("IMAGINC_CXX");
  std::vector<std::string> args{cxx && *cxx ? cxx : "c++"};
  args.insert(args.end(), objects.begin(), objects.end());
  args.push_back("-o");
  args.push_back(outputPath);
  // lld links in a fraction of bfd's time when it is installed.
  std::error_code ec;
  if (fs::exists("/usr/lib/llvm-19/bin/ld.lld", ec)) {
    args.push_back("-B/usr/lib/llvm-19/bin");
    args.push_back("-fuse-ld=lld");
  }
  // The runtime libraries carry debug information (RelWithDebInfo builds):
  // leaving it out of the executable halves the link time and the file.
  args.push_back("-Wl,--strip-debug");
  // The runtime is compiled with one section per function and datum: keep
  // only what main() and the module reach (the one tracer variant the scene's
  // descriptor names, not all sixteen).
  args.push_back("-Wl,--gc-sections");
  // The C++ runtime linked in, and a fixed load address, as for imaginc
  // (IMAGIN_STATIC_RUNTIME_LINK_FLAGS in the top CMakeLists.txt says why).
  for (const std::string &flag : split(IMAGIN_STATIC_RUNTIME_FLAGS, '|')) args.push_back(flag);
  args.push_back("-Wl,--start-group");
  args.insert(args.end(), libs.begin(), libs.end());
  args.push_back("-Wl,--end-group");
  // -ldl where dlopen is not in the C library (FFmpeg is opened at run time, by imagin_video).
  for (const std::string &sys : split(IMAGIN_SYSTEM_LIBS, '|')) args.push_back(sys);
  // (FreeType is opened at run time by text objects: runtime/shapes/FreeTypeLibrary.h.)
  for (const char *sys : {"-lpng", "-lz", "-lpthread", "-lm"}) args.push_back(sys);

  return runLinker(args, objects.front() + ".link.log", "the executable", error);
}

bool linkSharedObject(const std::string &objectPath, const std::string &outputPath, std::string &error) {
  // No libraries: the module's undefined symbols (the runtime's img_*
  // functions, the tracer variants, libm) are bound when imaginc opens it,
  // to imaginc's own exports and the libraries imaginc already has loaded.
  std::vector<std::string> args;
  std::error_code ec;
  if (fs::exists("/usr/lib/llvm-19/bin/ld.lld", ec)) {
    args = {"/usr/lib/llvm-19/bin/ld.lld", "-shared", "--strip-debug", objectPath, "-o", outputPath};
  } else {
    const char *cxx = std::getenv("IMAGINC_CXX");
    args = {cxx && *cxx ? cxx : "c++", "-shared", "-nostdlib", "-Wl,--strip-debug", objectPath, "-o", outputPath};
  }
  const std::string log = objectPath + ".link.log";
  bool ok = runLinker(args, log, "the shared object", error);
  fs::remove(log, ec);   // beside the cache's entries, unlike an executable's temporary directory
  return ok;
}

} // namespace imagin::codegen
