// btfx: capture, compress and render bidirectional texture functions. See README.md.
#include <malloc.h>

#include <cstdio>
#include <exception>

#include "base/error.h"
#include "base/temporary.h"
#include "cli/command.h"

int main(int argc, char** argv) {
  using namespace btfx;
  installFaultHandlers(); // before any thread: interrupts remove every temporary (base/temporary.h)
  // Per-polygon tensors (2.8 MB each) are allocated and freed thousands of times: keep freed memory in
  // the heap instead of returning it to the kernel, whose fresh pages then fault on first touch (about
  // a tenth of compression's time, measured by perf).
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  CLI::App root{"btfx: capture, compress and render the measured appearance of real objects (BTFs)", "btfx"};
  root.require_subcommand(1);
  root.set_version_flag("--version", "btfx 0.1.0");

  const std::vector<cli::Command> commands = {
      cli::addDemoCommand(root),
      cli::addDiffCommand(root),
      cli::addDeviceCommand(root),
      cli::addSynthCommand(root),
      cli::addViewCommand(root),
      cli::addRenderCommand(root),
      cli::addCompressCommand(root),
      cli::addInspectCommand(root),
      cli::addBenchCommand(root),
      cli::addAcquireCommand(root),
      cli::addBenchRenderCommand(root),   // after addBenchCommand: it adds to `bench`
      cli::addBenchLoadCommand(root),     // the same
      cli::addBenchFidelityCommand(root), // the same
      cli::addBenchReportCommand(root),   // the same
  };

  try {
    root.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return root.exit(e);
  } catch (const CLI::ParseError& e) {
    root.exit(e);
    return 2; // bad usage
  }

  try {
    for (const cli::Command& command : commands)
      if (command.app->parsed()) command.run();
    return 0;
  } catch (const Failure& f) {
    std::fprintf(stderr, "btfx: error: %s\n", f.error().describe().c_str());
    return f.error().exitCode();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "btfx: error: %s\n", e.what());
    return 1;
  }
}
