#include "compiler/codegen/ModuleCache.h"

#include "compiler/cache/CacheDirectory.h"

#include <llvm/ADT/StringExtras.h>
#include <llvm/Bitcode/BitcodeWriter.h>
#include <llvm/Config/llvm-config.h>
#include <llvm/Support/SHA256.h>
#include <llvm/Support/raw_ostream.h>
#include <llvm/TargetParser/Triple.h>

#include <filesystem>

namespace fs = std::filesystem;

namespace imagin::codegen {
namespace {

constexpr size_t kMaxEntries = 256;
constexpr char kMagic[] = "imaginc-module-cache-1\n";

std::string sha256(llvm::StringRef data) {
  llvm::SHA256 h;
  h.update(data);
  auto digest = h.final();
  return llvm::toHex(digest, /*LowerCase=*/true);
}

// The build of the code generator: the back end module this code is in (or
// the binary it is linked into); changes with every build.
std::string binaryIdentity() {
  static const std::string identity = identityOfCodeAt(reinterpret_cast<const void *>(&sha256));
  return identity;
}

} // namespace

ModuleCache ModuleCache::fromEnvironment(bool enabled) {
  ModuleCache cache;
  cache.directory_ = cacheDirectory(enabled);
  return cache;
}

std::string ModuleCache::keyOf(const llvm::Module &unoptimised, const llvm::TargetMachine &machine,
                               int optLevel) const {
  std::string text;
  llvm::raw_string_ostream os(text);
  llvm::WriteBitcodeToFile(unoptimised, os);
  os << "\n-O" << optLevel << "\n" << machine.getTargetTriple().str() << "\n"
     << machine.getTargetCPU() << "\n" << machine.getTargetFeatureString() << "\n"
     << LLVM_VERSION_STRING << "\n" << binaryIdentity() << "\n";
  os.flush();
  return sha256(text);
}

std::unique_ptr<llvm::MemoryBuffer> ModuleCache::load(const std::string &key) const {
  if (!enabled()) return nullptr;
  std::string all;
  if (!readWholeFile((fs::path(directory_) / (key + ".o")).string(), all)) return nullptr;
  // magic, key, checksum of the object, then the object.
  const size_t magic = sizeof kMagic - 1, header = magic + 64 + 1 + 64 + 1;
  if (all.size() <= header || all.compare(0, magic, kMagic) != 0 ||
      all.compare(magic, 64, key) != 0)
    return nullptr;
  llvm::StringRef object = llvm::StringRef(all).drop_front(header);
  if (sha256(object) != all.substr(magic + 65, 64)) return nullptr;
  return llvm::MemoryBuffer::getMemBufferCopy(object, "imaginc-cache-" + key);
}

void ModuleCache::store(const std::string &key, llvm::StringRef object) const {
  if (!enabled()) return;
  std::string entry = kMagic + key + "\n" + sha256(object) + "\n";
  entry.append(object.data(), object.size());
  if (writeFileAtomically((fs::path(directory_) / (key + ".o")).string(), entry))
    pruneCache(directory_, ".o", kMaxEntries);
}

} // namespace imagin::codegen
