// The app's document files without a window: open and save through the session, recent
// files, autosave only of a changed document, recovery of a crashed session's autosave as an
// untitled unsaved copy, and failures as messages that leave the document as it was.

#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "app/document_files.h"
#include "paint/document_commands.h"
#include "app_fixtures.h"

using namespace overcoat;
using namespace overcoat::app;
namespace fs = std::filesystem;

namespace {

const std::string kFilesSphere = std::string(OVERCOAT_DATA_DIR) + "/meshes/sphere.obj";

struct Files {
  // Apart per instance: a test holds two at once.
  static inline int instances = 0;
  fs::path dir = fs::temp_directory_path() /
                 ("overcoat-files-test-" + std::to_string(::getpid()) + "-" + std::to_string(++instances));
  MessageLog messages;
  DocumentSession session{messages, [] { return 0.0; }};
  int replaced = 0;
  DocumentFiles files{session, [this](Document d, const std::string& origin) {
                        session.replaceDocument(std::move(d), origin);
                        files.documentReplaced();
                        ++replaced;
                      }};
  Files() {
    fs::remove_all(dir);
    fs::create_directories(dir / "state");
  }
  ~Files() { fs::remove_all(dir); }
  std::string path(const std::string& name) const { return (dir / name).string(); }
  bool hasMessage(const std::string& part) const { return test::hasMessage(messages, part); }
};

}  // namespace

TEST_CASE("Files open and save through the session and remember what they touched", "[app][files]") {
  Files f;
  f.files.useStateDir(f.path("state"));
  CHECK(f.files.recentPaths().empty());
  f.session.importProxy(kFilesSphere);
  f.session.finish();
  REQUIRE(f.session.document().state().proxies.size() == 1);

  PaintSettings settings;
  settings.brush.widthPixels = 17.0;
  f.files.saveAs(f.path("a.json"), [&] { return settings; });
  f.session.finish();
  REQUIRE(fs::exists(f.path("a.json")));
  CHECK(!f.session.document().modified());
  CHECK(f.session.document().path() == f.path("a.json"));
  CHECK(f.session.document().state().settings.brush.widthPixels == 17.0);  // the tools in use went with it
  REQUIRE(f.files.recentPaths().size() == 1);
  CHECK(fs::equivalent(f.files.recentPaths()[0], f.path("a.json")));

  // Opened into a fresh session, read on the worker.
  Files g;
  g.files.useStateDir(g.path("state"));
  g.files.open(f.path("a.json"));
  g.session.finish();
  CHECK(g.replaced == 1);
  CHECK(g.session.document().state().proxies.size() == 1);
  CHECK(g.session.document().state().settings.brush.widthPixels == 17.0);
  CHECK(g.files.recentPaths().size() == 1);

  // A file that is not there, or not a painting: a message, and the open document stays.
  g.files.open(g.path("missing.json"));
  std::ofstream(g.path("bad.json")) << "{ not json";
  g.files.open(g.path("bad.json"));
  g.session.finish();
  CHECK(g.replaced == 1);
  CHECK(g.hasMessage("cannot open " + g.path("missing.json")));
  CHECK(g.hasMessage("cannot open " + g.path("bad.json")));
  CHECK(g.session.document().state().proxies.size() == 1);

  // Saving where no file can be: the error is thrown (or, queued, a message).
  CHECK_THROWS(g.files.saveNow(g.path("no/such/folder/b.json"), settings));
  g.files.saveAs(g.path("no/such/folder/b.json"), [&] { return settings; });
  g.session.finish();
  CHECK(g.hasMessage("save failed, the file was left as it was"));

  // New: an empty document.
  g.files.newDocument();
  g.session.finish();
  CHECK(g.replaced == 2);
  CHECK(g.session.document().state().proxies.empty());

  // The curve exports, and the field export of a proxy there is not.
  f.files.exportTo(DocumentExport::CurvesObj, f.path("c.obj"));
  f.files.exportTo(DocumentExport::CurvesJson, f.path("c.json"));
  f.session.finish();
  CHECK(fs::exists(f.path("c.obj")));
  CHECK(fs::exists(f.path("c.json")));
  g.files.exportTo(DocumentExport::FieldVdb, g.path("f.vdb"));
  g.session.finish();
  CHECK(!fs::exists(g.path("f.vdb")));
  CHECK(g.hasMessage("field export failed"));
}

TEST_CASE("Autosave writes a changed document once per interval, and a crash's autosave is recovered", "[app][files]") {
  Files f;
  const std::string state = f.path("state");
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    // A session that autosaves a changed document, then dies without cleaning up.
    int code = 0;
    try {
      MessageLog messages;
      DocumentSession session(messages, [] { return 0.0; });
      DocumentFiles files(session, [](Document, const std::string&) {});
      files.useStateDir(state);
      files.setAutosaveIntervalSeconds(10.0);
      files.autosaveTick(100.0);  // unchanged: nothing to save
      PaintSettings settings;
      settings.brush.widthPixels = 23.0;
      session.execute(setSettingsCommand(settings));
      files.autosaveTick(5.0);    // changed, but within the interval
      const bool none = !fs::exists(fs::path(state) / "recovery" / std::to_string(::getpid()) / "autosave.json");
      files.autosaveTick(100.0);  // changed and due
      const bool one = fs::exists(fs::path(state) / "recovery" / std::to_string(::getpid()) / "autosave.json");
      files.autosaveTick(200.0);  // unchanged since: no rotation
      const bool notRotated = !fs::exists(fs::path(state) / "recovery" / std::to_string(::getpid()) / "autosave.1.json");
      code = none && one && notRotated ? 0 : 3;
      ::_exit(code);  // here: leaving the block would run the store's clean-exit removal
    } catch (...) {
      code = 2;
    }
    ::_exit(code);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);

  f.files.useStateDir(state);
  REQUIRE(f.files.recoveryOffers().size() == 1);
  CHECK(f.hasMessage("an earlier session ended without saving"));
  f.files.recoverFirstOffer();
  f.session.finish();
  CHECK(f.replaced == 1);
  CHECK(f.files.recoveryOffers().empty());
  CHECK(f.session.document().state().settings.brush.widthPixels == 23.0);
  CHECK(f.session.document().path().empty());  // Save As, never over the original unasked
  CHECK(f.session.document().modified());      // quitting now asks first
  CHECK(f.hasMessage("recovered the autosave of an unsaved painting"));

  // Recovered once: not offered again.
  Files g;
  g.files.useStateDir(state);
  CHECK(g.files.recoveryOffers().empty());
}
