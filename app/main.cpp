// greencage: the editor and the command line (coords, deform, render, bench, example, cage); exit
// status 0 success, 1 internal error, 2 bad input or usage, 3 no OpenGL context (README).
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "app/command.h"
#include "core/util/errors.h"
#include "render/gl_context.h"

namespace {

/// Flushes and closes standard output, checking each step: a full disk or a closed pipe must not
/// pass for success. Throws IoError.
void closeStandardOutput() {
  const auto fail = [](int err) {
    return gc::IoError(std::string("standard output: cannot write: ") +
                       (err != 0 ? std::strerror(err) : "write error"));
  };
  errno = 0;
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) throw fail(errno);
  if (std::fclose(stdout) != 0) throw fail(errno);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "GreenCage: cage-based deformation with Green Coordinates (Lipman, Levin, Cohen-Or 2008) "
      "and Mean Value Coordinates.",
      "greencage"};
  app.set_version_flag("--version", std::string("greencage ") + GREENCAGE_VERSION);
  app.require_subcommand(0, 1);
  app.footer(
      "Exit status: 0 success, 1 internal error, 2 bad input or usage, 3 no OpenGL context.");
  const std::vector<gc::Command> commands = {gc::addCoordsCommand(app), gc::addDeformCommand(app),
                                             gc::addRenderCommand(app), gc::addBenchCommand(app),
                                             gc::addExampleCommand(app),
                                             gc::addCageCommand(app)};
  const gc::Command editor = gc::addEditorOptions(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "greencage: %s (see greencage --help)\n", e.what());
    return 2;
  }
  try {
    int status = -1;
    for (const auto& c : commands)
      if (status < 0 && c.parser->parsed()) status = c.run();
    if (status < 0) status = editor.run();
    closeStandardOutput();
    return status;
  } catch (const gc::GlUnavailable& e) {
    std::fprintf(stderr, "greencage: %s\n", e.what());
    return 3;
  } catch (const gc::Error& e) {
    std::fprintf(stderr, "greencage: %s\n", e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "greencage: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "greencage: internal error: %s\n", e.what());
    return 1;
  }
}
