// The cache directory and its file helpers.
#include "compiler/cache/CacheDirectory.h"

#include <algorithm>
#include <dlfcn.h>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;

namespace imagin {

std::string cacheDirectory(bool enabled) {
  if (!enabled) return "";
  const char *explicitDir = std::getenv("IMAGINC_CACHE_DIR");
  if (explicitDir && std::string_view(explicitDir) == "off") return "";
  if (explicitDir && *explicitDir) return explicitDir;
  if (const char *xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::string(xdg) + "/imaginc";
  if (const char *home = std::getenv("HOME"); home && *home) return std::string(home) + "/.cache/imaginc";
  return "";
}

std::string fileIdentity(const std::string &path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) return "unknown";
  return std::to_string(st.st_size) + ":" + std::to_string(st.st_mtim.tv_sec) + "." +
         std::to_string(st.st_mtim.tv_nsec);
}

std::string identityOfCodeAt(const void *address) {
  Dl_info info;
  if (dladdr(address, &info) != 0 && info.dli_fname && *info.dli_fname) {
    std::error_code ec;
    // The main program's name may be relative (argv[0]); /proc/self/exe is not.
    fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (!ec && fs::equivalent(info.dli_fname, self, ec)) return fileIdentity(self.string());
    return fileIdentity(info.dli_fname);
  }
  return fileIdentity("/proc/self/exe");
}

bool writeFileAtomically(const std::string &path, std::string_view bytes) {
  std::error_code ec;
  fs::path final(path);
  if (final.has_parent_path()) fs::create_directories(final.parent_path(), ec);
  fs::path partial = final;
  partial += ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    if (!out) return false;
    out.write(bytes.data(), std::streamsize(bytes.size()));
    out.close();
    if (!out) {
      fs::remove(partial, ec);
      return false;
    }
  }
  fs::rename(partial, final, ec);
  if (ec) {
    fs::remove(partial, ec);
    return false;
  }
  return true;
}

bool readWholeFile(const std::string &path, std::string &bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return !in.bad();
}

void pruneCache(const std::string &directory, const std::string &suffix, size_t keep,
                std::initializer_list<const char *> siblingSuffixes) {
  std::error_code ec;
  std::vector<std::pair<fs::file_time_type, fs::path>> entries;
  for (auto it = fs::directory_iterator(directory, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      entries.push_back({it->last_write_time(ec), it->path()});
  }
  if (entries.size() <= keep) return;
  std::sort(entries.begin(), entries.end());
  for (size_t i = 0; i + keep < entries.size(); ++i) {
    const fs::path &p = entries[i].second;
    std::string stem = p.string().substr(0, p.string().size() - suffix.size());
    fs::remove(p, ec);
    for (const char *sibling : siblingSuffixes) fs::remove(stem + sibling, ec);
  }
}

} // namespace imagin
