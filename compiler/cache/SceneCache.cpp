// The --jit scene cache (SceneCache.h).
#include "compiler/cache/SceneCache.h"

#include "compiler/cache/CacheDirectory.h"
#include "compiler/cache/ShaderBindings.h"
#include "runtime/math/Fingerprint.h"
#include "runtime/scene/SceneSerialize.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>
#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#endif

namespace fs = std::filesystem;

namespace imagin {

namespace {

constexpr size_t kMaxEntries = 64;
constexpr const char kEntryMagic[] = "imaginc-scene-cache-2";
constexpr const char kDescriptorSymbol[] = "imagin_compiled_scene";

// Every field of the module, in order: what the generated code, its
// descriptor and its messages are made from. (A field added to ir::Module
// must be added here.)
void addModule(Fingerprint &f, const ir::Module &m) {
  f.addU64(m.files.size());
  for (const std::string &file : m.files) f.add(file);
  f.addU64(m.locations.size());
  for (const ir::Location &l : m.locations) {
    f.addU64(l.file);
    f.addU64(uint64_t(l.line) << 32 | l.column);
    f.addU64(l.length);
  }
  f.addU64(m.globals.size());
  for (const ir::Global &g : m.globals) {
    f.add(g.name);
    f.addU64(uint64_t(g.isArray) << 32 | g.loc);
  }
  f.addU64(m.strings.size());
  for (const std::string &s : m.strings) f.add(s);
  f.addU64(m.entry);
  f.addU64(m.functions.size());
  for (const ir::Function &fn : m.functions) {
    f.add(fn.name);
    f.addU64(uint64_t(fn.kind) | uint64_t(fn.returnType) << 8 | uint64_t(fn.templateCategory) << 16);
    f.addU64(uint64_t(fn.numParams) << 32 | fn.numRegs);
    f.addU64(fn.loc);
    f.addU64(fn.localNames.size());
    for (const std::string &n : fn.localNames) f.add(n);
    f.addU64(fn.blocks.size());
    for (const ir::Block &b : fn.blocks) {
      f.addU64(b.instrs.size());
      for (const ir::Instr &i : b.instrs) {
        f.addU64(uint64_t(i.op) | uint64_t(i.type) << 16 | uint64_t(i.kind) << 24 | uint64_t(i.field) << 40);
        f.addU64(uint64_t(i.result) << 32 | i.imm);
        f.addF64(i.num);
        f.addU64(uint64_t(i.target) << 32 | i.target2);
        f.addU64(uint64_t(i.callee) << 32 | i.loc);
        f.addU64(i.ops.size());
        for (ir::Reg r : i.ops) f.addU64(r);
      }
    }
  }
}

// The processor the JIT generates code for: its identification and feature
// words (cpuid leaves 0, 1 and 7), or /proc/cpuinfo elsewhere.
void addHostCpu(Fingerprint &f) {
#if defined(__x86_64__) || defined(__i386__)
  unsigned r[4] = {};
  __get_cpuid(0, &r[0], &r[1], &r[2], &r[3]);
  f.add(r, sizeof r);
  __get_cpuid(1, &r[0], &r[1], &r[2], &r[3]);
  r[1] &= 0x00ffffffu;   // EBX bits 24-31: the APIC id of the core this thread runs on
  f.add(r, sizeof r);
  unsigned s[4] = {};
  __get_cpuid_count(7, 0, &s[0], &s[1], &s[2], &s[3]);
  f.add(s, sizeof s);
#else
  std::string info;
  readWholeFile("/proc/cpuinfo", info);
  f.add(info);
#endif
}

struct EntryRecord {
  std::string key;
  uint64_t soSize = 0, bindingsSize = 0;
  std::string soPrint, bindingsPrint;
  bool hasBindings = false;
};

std::string fingerprintOf(std::string_view bytes) {
  Fingerprint f;
  f.add(bytes.data(), bytes.size());
  return f.hex();
}

std::string formatEntry(const EntryRecord &e) {
  std::ostringstream out;
  out << kEntryMagic << "\n" << e.key << "\n" << e.soSize << " " << e.soPrint << "\n"
      << (e.hasBindings ? 1 : 0) << " " << e.bindingsSize << " " << (e.hasBindings ? e.bindingsPrint : "-") << "\n";
  return out.str();
}

bool parseEntry(const std::string &text, EntryRecord &e) {
  std::istringstream in(text);
  std::string magic;
  int hasBindings = 0;
  if (!std::getline(in, magic) || magic != kEntryMagic) return false;
  if (!(in >> e.key >> e.soSize >> e.soPrint >> hasBindings >> e.bindingsSize >> e.bindingsPrint)) return false;
  e.hasBindings = hasBindings == 1;
  return true;
}

} // namespace

SceneCache SceneCache::fromEnvironment(bool enabled) {
  SceneCache cache;
  const char *off = std::getenv("IMAGINC_SCENE_CACHE");
  if (off && std::string_view(off) == "off") return cache;
  cache.directory_ = cacheDirectory(enabled);
  return cache;
}

std::string SceneCache::path(const std::string &key, const char *suffix) const {
  return (fs::path(directory_) / (key + suffix)).string();
}

std::string SceneCache::keyOf(const CompileInput &input, const CodegenOptions &options,
                              const std::string &buildIdentity) const {
  Fingerprint f;
  f.add(std::string_view(kEntryMagic));
  f.add(buildIdentity);
  addHostCpu(f);
  f.addU64(uint64_t(options.optLevel) | uint64_t(options.specialize) << 8);
  f.add(options.cpu);
  f.add(options.triple);
  f.addU64(uint64_t(input.clockDependent) | uint64_t(input.staticScene != nullptr) << 1);
  f.addU64(input.staticSeed);
  f.add(input.sceneName);
  f.addU64(input.searchPath.size());
  for (const std::string &dir : input.searchPath) f.add(dir);
  if (input.module) addModule(f, *input.module);
  if (input.staticScene) f.add(fingerprintScene(*input.staticScene));
  return f.hex();
}

const ImgCompiledScene *SceneCache::load(const std::string &key, Scene *staticScene) const {
  if (!enabled()) return nullptr;
  std::string entryText, so, bindings;
  EntryRecord e;
  if (!readWholeFile(path(key, ".entry"), entryText) || !parseEntry(entryText, e) || e.key != key) return nullptr;
  if (e.hasBindings != (staticScene != nullptr)) return nullptr;
  const std::string soPath = path(key, ".scene.so");
  if (!readWholeFile(soPath, so) || so.size() != e.soSize || fingerprintOf(so) != e.soPrint) return nullptr;
  if (e.hasBindings && (!readWholeFile(path(key, ".bindings"), bindings) || bindings.size() != e.bindingsSize ||
                     fingerprintOf(bindings) != e.bindingsPrint))
    return nullptr;
  // RTLD_NOW: a symbol this imaginc lacks fails here, as a miss.
  void *handle = dlopen(soPath.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) return nullptr;
  auto *descriptor = static_cast<const ImgCompiledScene *>(dlsym(handle, kDescriptorSymbol));
  // The bindings last: they change the scene only when everything else held.
  if (!descriptor || descriptor->version != IMG_COMPILED_SCENE_VERSION ||
      (staticScene && !applyShaderBindings(bindings, *staticScene))) {
    dlclose(handle);
    return nullptr;
  }
  return descriptor;
}

void SceneCache::store(const std::string &key, const BackendApi &api, const JitCompiledScene &compiled) const {
  if (!enabled() || compiled.objectCode().empty()) return;
  std::error_code ec;
  const std::string pid = std::to_string(::getpid());
  const std::string objectPath = path(key, (".scene.o.tmp." + pid).c_str());
  const std::string linkedPath = path(key, (".scene.so.tmp." + pid).c_str());
  auto cleanup = [&] {
    fs::remove(objectPath, ec);
    fs::remove(linkedPath, ec);
  };
  std::string error;
  if (!writeFileAtomically(objectPath, compiled.objectCode()) ||
      !api.linkSharedObject(objectPath, linkedPath, error)) {
    cleanup();
    return;
  }
  EntryRecord e;
  e.key = key;
  std::string so;
  if (!readWholeFile(linkedPath, so)) {
    cleanup();
    return;
  }
  e.soSize = so.size();
  e.soPrint = fingerprintOf(so);
  std::string bindingBytes;
  if (const Scene *scene = compiled.staticScene()) {
    bindingBytes = encodeShaderBindings(*scene);
    e.hasBindings = true;
    e.bindingsSize = bindingBytes.size();
    e.bindingsPrint = fingerprintOf(bindingBytes);
  }
  fs::rename(linkedPath, path(key, ".scene.so"), ec);
  bool ok = !ec && (!e.hasBindings || writeFileAtomically(path(key, ".bindings"), bindingBytes)) &&
            writeFileAtomically(path(key, ".entry"), formatEntry(e));
  cleanup();
  if (ok) pruneCache(directory_, ".entry", kMaxEntries, {".scene.so", ".bindings"});
}

} // namespace imagin
