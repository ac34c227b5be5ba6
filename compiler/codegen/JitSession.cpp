#include "compiler/codegen/JitSession.h"

#include "compiler/codegen/AbiSymbols.h"
#include "compiler/codegen/Optimizer.h"
#include "runtime/render/Integrator.h"

#include <llvm/ExecutionEngine/Orc/Core.h>
#include <llvm/ExecutionEngine/Orc/JITTargetMachineBuilder.h>
#include <llvm/Support/Error.h>

namespace imagin::codegen {

namespace {

std::string message(llvm::Error e) { return llvm::toString(std::move(e)); }

llvm::CodeGenOptLevel jitCodegenLevel(int optLevel) {
  switch (optLevel) {
  case 0: return llvm::CodeGenOptLevel::None;
  case 1: return llvm::CodeGenOptLevel::Less;
  case 3: return llvm::CodeGenOptLevel::Aggressive;
  default: return llvm::CodeGenOptLevel::Default;
  }
}

} // namespace

std::unique_ptr<JitSession> JitSession::create(const CodegenOptions &options, std::string &error) {
  initializeNativeTarget();
  auto jtmb = llvm::orc::JITTargetMachineBuilder::detectHost();
  if (!jtmb) {
    error = message(jtmb.takeError());
    return nullptr;
  }
  jtmb->setCodeGenOptLevel(jitCodegenLevel(options.optLevel));
  // Position-independent, as for executables: the scene cache links the same
  // object into a shared object that imaginc opens without LLVM.
  jtmb->setRelocationModel(llvm::Reloc::PIC_);
  llvm::TargetOptions to;
  to.AllowFPOpFusion = llvm::FPOpFusion::Strict;   // as in the evaluator: no fma contraction
  jtmb->setOptions(to);
  auto machine = jtmb->createTargetMachine();
  if (!machine) {
    error = message(machine.takeError());
    return nullptr;
  }
  auto jit = llvm::orc::LLJITBuilder().setJITTargetMachineBuilder(std::move(*jtmb)).create();
  if (!jit) {
    error = message(jit.takeError());
    return nullptr;
  }
  auto session = std::unique_ptr<JitSession>(new JitSession());
  session->jit_ = std::move(*jit);
  session->machine_ = std::move(*machine);

  // The runtime's functions by address, ahead of any process lookup.
  llvm::orc::SymbolMap symbols;
  for (const AbiSymbol &sym : abiSymbols()) {
    if (!sym.address) continue;
    symbols[session->jit_->mangleAndIntern(sym.name)] = {
        llvm::orc::ExecutorAddr::fromPtr(sym.address),
        llvm::JITSymbolFlags::Exported | llvm::JITSymbolFlags::Callable};
  }
  // The tracer variants a module's descriptor may name (data, not functions).
  for (const TracerSymbol &t : tracerSymbols())
    symbols[session->jit_->mangleAndIntern(t.name)] = {llvm::orc::ExecutorAddr::fromPtr(t.variant),
                                                       llvm::JITSymbolFlags::Exported};
  if (auto err = session->jit_->getMainJITDylib().define(llvm::orc::absoluteSymbols(std::move(symbols)))) {
    error = message(std::move(err));
    return nullptr;
  }
  return session;
}

bool JitSession::addObject(std::unique_ptr<llvm::MemoryBuffer> object, std::string &error) {
  if (auto err = jit_->addObjectFile(std::move(object))) {
    error = message(std::move(err));
    return false;
  }
  return true;
}

void *JitSession::lookup(const std::string &name, std::string &error) {
  auto addr = jit_->lookup(name);
  if (!addr) {
    error = message(addr.takeError());
    return nullptr;
  }
  return addr->toPtr<void *>();
}

} // namespace imagin::codegen
