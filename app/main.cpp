// greencage: the editor and the command line (coords, deform, render, bench, example); exit
// statuses as in DESIGN.md.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "app/command.h"
#include "core/errors.h"
#include "render/gl_context.h"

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
                                             gc::addExampleCommand(app)};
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
    for (const auto& c : commands)
      if (c.parser->parsed()) return c.run();
    return editor.run();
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
